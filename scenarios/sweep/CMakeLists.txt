# dsloc_sweep: parameter sweeps of closed-loop scenarios: the spec and its job list, the
# overrides, one job's run and metrics, the forked workers, the SQLite results store, its report
# and its gnuplot plots. The only dsloc library that links SQLite.
dsloc_library(dsloc_sweep
  SOURCES
    gnuplot_run.cc
    sweep_cells.cc
    sweep_extra_jobs.cc
    sweep_html.cc
    sweep_job.cc
    sweep_merge.cc
    sweep_metrics.cc
    sweep_overrides.cc
    sweep_plot.cc
    sweep_plot_files.cc
    sweep_points.cc
    sweep_refine.cc
    sweep_report.cc
    sweep_runner.cc
    sweep_spec.cc
    sweep_store.cc
  PUBLIC dsloc_scenarios
  PRIVATE SQLite::SQLite3)
