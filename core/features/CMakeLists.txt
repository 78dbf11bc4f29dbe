# Hough line extraction from scans and the line feature map of a grid (ASF, polygonal test).
dsloc_library(dsloc_features SOURCES scan_lines.cc feature_map.cc
              PUBLIC dsloc_map PRIVATE opencv_core opencv_imgproc)
