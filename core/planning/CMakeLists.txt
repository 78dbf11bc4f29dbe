# Behaviours of the localization net's action set 6: planned path tracking (P12), random motion
# (P13).
dsloc_library(dsloc_planning
  SOURCES
    free_space.cc
    grid_planner.cc
    path_follower.cc
    random_explorer.cc
    side_step.cc
  PUBLIC dsloc_map
  PRIVATE opencv_imgproc)
