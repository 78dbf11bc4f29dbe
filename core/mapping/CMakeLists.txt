# Offline map building: scan registration, original and modified HIMM, map comparison.
dsloc_library(dsloc_mapping
              SOURCES himm.cc map_builder.cc map_compare.cc scan_registration.cc scan_match_field.cc
                      reference_field.cc
              PUBLIC dsloc_sensor_model opencv_core PRIVATE Eigen3::Eigen)
