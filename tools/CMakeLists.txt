# tools/: the dsloc command-line program and the benchmarks.
add_executable(dsloc)
target_sources(dsloc PRIVATE
  cli_common.cc
  cmd_keys.cc
  cmd_map.cc
  cmd_net.cc
  cmd_render.cc
  cmd_replay.cc
  cmd_run.cc
  cmd_sim.cc
  main.cc
  map_inputs.cc
  render_closed_loop.cc
  render_run.cc
)
target_include_directories(dsloc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(dsloc PRIVATE DSLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dsloc PRIVATE dsloc_scenarios dsloc_render CLI11::CLI11 dsloc_warnings)
# dsloc sweep: the SQLite results store lives here, not in core.
target_sources(dsloc PRIVATE cmd_sweep.cc sweep_plot.cc sweep_report.cc sweep_runner.cc sweep_store.cc)
target_link_libraries(dsloc PRIVATE SQLite::SQLite3 opencv_core opencv_imgproc opencv_imgcodecs)

if(DSLOC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
