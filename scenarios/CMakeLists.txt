# dsloc_scenarios: scenario schema and loader, run loop, expectation checker; the scenario files.
add_library(dsloc_scenarios STATIC)
target_sources(dsloc_scenarios PRIVATE
  sim_run.cc
  sim_scenario.cc
)
target_link_libraries(dsloc_scenarios PUBLIC dsloc_sim PRIVATE dsloc_warnings)
