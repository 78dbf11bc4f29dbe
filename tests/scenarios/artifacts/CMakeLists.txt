# The folder of a failed run (scenarios/artifacts): trace, H.264 clip, README.txt.
dsloc_add_test(dsloc_run_artifacts_tests
  SOURCES
    failure_artifacts_test.cc
  LIBS dsloc_run_artifacts nlohmann_json::nlohmann_json opencv_videoio)
