# Frames of scenario runs (scenarios/render): rendering never changes the run.
dsloc_add_test(dsloc_scenario_render_tests
  SOURCES
    closed_loop_render_test.cc
    render_run_test.cc
  LIBS dsloc_scenario_render)
