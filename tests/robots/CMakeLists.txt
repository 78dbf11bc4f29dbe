dsloc_add_test(dsloc_robots_tests SANITIZE
  SOURCES
    drive_kinematics_test.cc
    robot_yaml_test.cc
    twist_test.cc
    wheel_odometry_test.cc
  LIBS dsloc_robots)
