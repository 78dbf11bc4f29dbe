# dsloc_scenarios: scenario schema and loader, run loop, expectation checker; the scenario files.
add_library(dsloc_scenarios STATIC)
target_sources(dsloc_scenarios PRIVATE
  behaviour_controller.cc
  closed_loop.cc
  expectations.cc
  run_scenario.cc
  sim_run.cc
  sim_scenario.cc
)
target_link_libraries(dsloc_scenarios PUBLIC dsloc_sim PRIVATE dsloc_warnings)
add_subdirectory(sweep)
