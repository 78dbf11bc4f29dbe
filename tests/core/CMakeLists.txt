dsloc_add_test(dsloc_core_tests
  SOURCES
    occupancy_grid_test.cc
    pose2_test.cc
    random_test.cc
    ray_cast_exact_test.cc
    ray_cast_marching_test.cc
    ray_cast_strip_table_test.cc
  LIBS dsloc_core)

add_subdirectory(io)
add_subdirectory(petri)
