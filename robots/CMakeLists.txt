# dsloc_robots: PSR1, PSR2 and Jinny as data (robots/*.yaml) plus their drive and odometry models.
add_library(dsloc_robots STATIC)
target_sources(dsloc_robots PRIVATE
  omni_drive.cc
  robot_yaml.cc
  wheel_odometry.cc
)
target_link_libraries(dsloc_robots PUBLIC dsloc_core dsloc_core_io PRIVATE Eigen3::Eigen dsloc_warnings)
