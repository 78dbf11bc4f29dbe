dsloc_add_test(dsloc_core_tests
  SOURCES
    occupancy_grid_test.cc
    pose2_test.cc
    random_test.cc
  LIBS dsloc_core)

add_subdirectory(io)
add_subdirectory(petri)
