# dsloc_scenario_mcap: a run's data (map, scans, poses, samples, transforms, pedestrians, marking
# and firings) as Foxglove JSON channels in an MCAP file, through dsloc_mcap.
add_library(dsloc_scenario_mcap STATIC)
target_sources(dsloc_scenario_mcap PRIVATE
  foxglove_messages.cc
  foxglove_schemas.cc
  mcap_recorder.cc
  run_mcap.cc
)
target_include_directories(dsloc_scenario_mcap PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dsloc_scenario_mcap PUBLIC dsloc_scenarios dsloc_mcap PRIVATE dsloc_warnings)
add_library(dsloc::scenario_mcap ALIAS dsloc_scenario_mcap)
