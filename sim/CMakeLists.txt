# dsloc_sim: the Box2D world, robots' bodies and sensors, pedestrians, run loop and trace.
add_library(dsloc_sim STATIC)
target_sources(dsloc_sim PRIVATE
  crowd.cc
  crowd_contacts.cc
  crowd_forces.cc
  discs_in_view.cc
  fixture_nearest.cc
  lrf.cc
  physics_world.cc
  physics_world_raster.cc
  robot_body.cc
  simulation.cc
  spatial_hash.cc
  static_geometry.cc
  static_geometry_build.cc
  trace.cc
  trace_diff.cc
  trace_format.cc
  walker_contacts.cc
  world_yaml.cc
)
target_link_libraries(dsloc_sim PUBLIC dsloc_robots dsloc_core_io box2d::box2d nlohmann_json::nlohmann_json
                      PRIVATE dsloc_warnings)
add_subdirectory(render)
