# Behaviours of the localization net's action set 6: planned path tracking (P12), random motion
# (P13). Part of dsloc_core.
target_sources(dsloc_core PRIVATE
  free_space.cc
  grid_planner.cc
  path_follower.cc
  random_explorer.cc
)
