# dsloc_sweep: parameter sweeps of closed-loop scenarios: the spec and its job list, the
# overrides, one job's run and metrics, the forked workers, the SQLite results store, its report
# and plot. The only dsloc library that links SQLite.
dsloc_library(dsloc_sweep
  SOURCES
    sweep_job.cc
    sweep_merge.cc
    sweep_metrics.cc
    sweep_overrides.cc
    sweep_plot.cc
    sweep_points.cc
    sweep_report.cc
    sweep_runner.cc
    sweep_spec.cc
    sweep_store.cc
  PUBLIC dsloc_scenarios
  PRIVATE SQLite::SQLite3 opencv_core opencv_imgproc opencv_imgcodecs)
