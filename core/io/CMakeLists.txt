# dsloc_core_io: file formats (strict YAML reading, ROS map_server maps, CARMEN logs, feature maps).
dsloc_library(dsloc_core_io
  SOURCES
    atomic_file.cc
    carmen_geometry.cc
    carmen_log.cc
    carmen_log_file.cc
    carmen_messages.cc
    carmen_timestamps.cc
    feature_map_io.cc
    map_server.cc
    output_batch.cc
    output_guard.cc
    petri_net_dot.cc
    petri_net_pnml.cc
    petri_net_yaml.cc
    pgm_image.cc
    png_image.cc
    yaml_map.cc
    yaml_map_lists.cc
  PUBLIC dsloc_features dsloc_petri yaml-cpp
  PRIVATE PNG::PNG ZLIB::ZLIB pugixml::pugixml)
add_subdirectory(mcap)
