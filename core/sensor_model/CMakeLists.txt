# Similarity functions p(o | s, m): RISF, ASF and the baseline sensor models.
dsloc_library(dsloc_sensor_model SOURCES similarity_risf.cc similarity_asf.cc similarity_baselines.cc
              PUBLIC dsloc_features dsloc_raycast)
