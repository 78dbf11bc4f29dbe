# dsloc_scenarios: scenario schema and loader, run loop, expectation checker, run metrics, map
# inputs (a log or a simulated run) and log replay; the scenario files. Beside it, one library per
# folder: mcap/ (dsloc_scenario_mcap, Foxglove channels in MCAP), sweep/ (dsloc_sweep, SQLite),
# render/ (dsloc_scenario_render, GL through dsloc_render), artifacts/ (dsloc_run_artifacts, the
# folder of a failed run) and synthetic/ (dsloc_synthetic,
# procedural worlds and scans for tests and benchmarks).
add_library(dsloc_scenarios STATIC)
target_sources(dsloc_scenarios PRIVATE
  behaviour_controller.cc
  checked_run.cc
  closed_loop.cc
  crowd_reader.cc
  determinism_check.cc
  expectations.cc
  expectations_reader.cc
  fault_event_reader.cc
  junit_report.cc
  log_replay.cc
  map_build.cc
  map_source.cc
  published_error.cc
  run_metrics.cc
  run_scenario.cc
  seed_list.cc
  seed_runs.cc
  sensor_faults.cc
  sim_run.cc
  sim_scenario.cc
  yaml_patch.cc
)
target_include_directories(dsloc_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dsloc_scenarios PUBLIC dsloc_sim dsloc_core PRIVATE pugixml::pugixml dsloc_warnings)
add_library(dsloc::scenarios ALIAS dsloc_scenarios)
add_subdirectory(mcap)
add_subdirectory(render)
add_subdirectory(artifacts)
add_subdirectory(sweep)
add_subdirectory(synthetic)
