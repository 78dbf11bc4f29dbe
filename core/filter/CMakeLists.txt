# The sample-based filter of eq. (1): samples, motion model, weighting, resampling.
dsloc_library(dsloc_filter
              SOURCES motion_model.cc particle_filter.cc resampling.cc sample_init.cc sample_mode.cc
                      sample_variance.cc
              PUBLIC dsloc_sensor_model)
