# The sweep library (spec, overrides, jobs, metrics), part of dsloc_scenarios; no files or SQLite.
target_sources(dsloc_scenarios PRIVATE
  sweep_job.cc
  sweep_metrics.cc
  sweep_overrides.cc
  sweep_points.cc
  sweep_spec.cc
)
