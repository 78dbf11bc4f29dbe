# Offline map building: scan registration, original and modified HIMM, map comparison.
dsloc_library(dsloc_mapping
              SOURCES end_point_agreement.cc himm.cc loop_closure.cc map_builder.cc map_compare.cc
                      scan_registration.cc scan_match_field.cc reference_field.cc
              PUBLIC dsloc_sensor_model dsloc_pose_graph opencv_core PRIVATE Eigen3::Eigen)
