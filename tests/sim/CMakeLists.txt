dsloc_add_test(dsloc_sim_tests SANITIZE
  SOURCES
    crowd_test.cc
    lrf_test.cc
    physics_world_test.cc
    robot_body_test.cc
    trace_diff_test.cc
    trace_format_test.cc
    world_yaml_test.cc
  LIBS dsloc_sim)
add_subdirectory(render)
