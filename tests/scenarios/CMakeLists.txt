dsloc_add_test(dsloc_scenarios_tests
  SOURCES
    expectations_test.cc
    motion_script_test.cc
    sim_run_test.cc
    sim_scenario_test.cc
  LIBS dsloc_scenarios)
