# The folder of a failed run (scenarios/artifacts): trace, MCAP, H.264 clip, README.txt.
dsloc_add_test(dsloc_run_artifacts_tests
  SOURCES
    failure_artifacts_test.cc
  LIBS dsloc_run_artifacts dsloc_mcap nlohmann_json::nlohmann_json opencv_videoio)
