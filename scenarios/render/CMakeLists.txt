# dsloc_scenario_render: frames of a scenario's run (simulation-only or closed loop) at video
# frame times, for `dsloc render`, its tests and the render benchmark.
dsloc_library(dsloc_scenario_render
  SOURCES
    render_closed_loop.cc
    render_run.cc
    renderable_scenario.cc
  PUBLIC dsloc_render dsloc_scenarios)
