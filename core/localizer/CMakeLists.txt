# The discrete-status localizer: the filter, the status measures and the Petri net together.
dsloc_library(dsloc_localizer
              SOURCES ambiguity_check.cc discrete_status_localizer.cc estimate_refinement.cc
                      internal/check_keys.cc localizer_checks.cc localizer_key_text.cc
                      localizer_keys.cc localizer_places.cc localizer_refinement.cc
                      localizer_step_names.cc lost_detector.cc re_registration.cc
                      scan_informed_spread.cc update_observation.cc
              PUBLIC dsloc_filter dsloc_status dsloc_petri dsloc_matching dsloc_mapping
              PRIVATE Eigen3::Eigen)
