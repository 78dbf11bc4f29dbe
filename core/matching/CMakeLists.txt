# Global scan matching: a Gaussian score grid of the map and branch-and-bound search over it.
dsloc_library(dsloc_matching SOURCES score_grid.cc global_scan_matcher.cc scan_odometry.cc
              internal/max_pyramid.cc
              PUBLIC dsloc_map)
