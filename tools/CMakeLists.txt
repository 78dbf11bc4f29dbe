# tools/: the dsloc command-line program (argument parsing and printing over the libraries) and
# the benchmarks.
add_executable(dsloc)
target_sources(dsloc PRIVATE
  cmd_keys.cc
  cmd_map.cc
  cmd_net.cc
  cmd_render.cc
  cmd_replay.cc
  cmd_run.cc
  cmd_run_artifacts.cc
  cmd_run_determinism.cc
  cmd_run_seeds.cc
  cmd_sim.cc
  cmd_sweep.cc
  main.cc
)
target_include_directories(dsloc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(dsloc PRIVATE DSLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dsloc PRIVATE dsloc_scenarios dsloc_scenario_mcap dsloc_scenario_render dsloc_run_artifacts dsloc_sweep
                      CLI11::CLI11 opencv_core opencv_imgcodecs dsloc_warnings)

if(DSLOC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
