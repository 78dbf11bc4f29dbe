dsloc_add_test(dsloc_planning_tests SANITIZE
  SOURCES
    grid_planner_test.cc
    open_list_test.cc
    path_follower_test.cc
    random_explorer_test.cc
    side_step_test.cc
  LIBS dsloc_core)
