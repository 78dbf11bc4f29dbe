# dsloc_core_io: file formats (strict YAML reading, ROS map_server maps, CARMEN logs, feature maps).
add_library(dsloc_core_io STATIC)
target_sources(dsloc_core_io PRIVATE
  carmen_log.cc
  feature_map_io.cc
  map_server.cc
  petri_net_dot.cc
  petri_net_pnml.cc
  petri_net_yaml.cc
  pgm_image.cc
  yaml_map.cc
)
target_link_libraries(dsloc_core_io PUBLIC dsloc_core yaml-cpp opencv_imgcodecs ZLIB::ZLIB
                      PRIVATE pugixml::pugixml dsloc_warnings)
