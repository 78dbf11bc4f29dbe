# The occupancy grid and its Euclidean distance field.
dsloc_library(dsloc_map SOURCES occupancy_grid.cc distance_field.cc
              PUBLIC dsloc_common PRIVATE opencv_imgproc)
