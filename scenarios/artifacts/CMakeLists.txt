# dsloc_run_artifacts: the folder of a failed run (trace, MCAP, H.264 clip, README.txt) for
# `dsloc run --artifacts`; renders through dsloc_scenario_render (GL stays in sim/render).
dsloc_library(dsloc_run_artifacts
  SOURCES
    failure_artifacts.cc
  PUBLIC dsloc_scenario_render dsloc_scenario_mcap dsloc_scenarios)
