dsloc_add_test(dsloc_sim_tests SANITIZE
  SOURCES
    crowd_test.cc
    discs_in_view_test.cc
    lrf_test.cc
    physics_world_test.cc
    robot_body_test.cc
    spatial_hash_test.cc
    static_geometry_test.cc
    trace_diff_test.cc
    trace_format_test.cc
    walker_contacts_test.cc
    world_yaml_test.cc
  LIBS dsloc_sim)
add_subdirectory(render)
