# 2D pose graph optimisation (nonlinear least squares by Ceres).
dsloc_library(dsloc_pose_graph
              SOURCES pose_graph_2d.cc
              PUBLIC dsloc_common PRIVATE Ceres::ceres)
