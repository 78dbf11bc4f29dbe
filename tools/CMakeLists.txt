# tools/: the dsloc command-line program (argument parsing and printing over the libraries) and
# the benchmarks.
add_executable(dsloc)
target_sources(dsloc PRIVATE
  cli_carmen.cc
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
  cmd_sweep_refine.cc
  cmd_sweep_report.cc
  main.cc
)
target_include_directories(dsloc PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The commit the program was built from (dsloc sweep keeps it in its stores), refreshed every build.
add_custom_target(dsloc_commit_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/dsloc_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/dsloc_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/dsloc_commit.h
  COMMENT "dsloc commit")
add_dependencies(dsloc dsloc_commit_header)
target_compile_definitions(dsloc PRIVATE DSLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dsloc PRIVATE dsloc_scenarios dsloc_scenario_mcap dsloc_scenario_render dsloc_run_artifacts dsloc_sweep
                      CLI11::CLI11 opencv_core dsloc_warnings)

if(DSLOC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
