# dsloc_core: the localization library (no Box2D, no GL, no file formats, no clock).
add_library(dsloc_core STATIC)
target_sources(dsloc_core PRIVATE
  discrete_status_localizer.cc
  distance_field.cc
  feature_map.cc
  himm.cc
  map_builder.cc
  map_compare.cc
  motion_model.cc
  occupancy_grid.cc
  particle_filter.cc
  random.cc
  ray_cast_exact.cc
  ray_cast_marching.cc
  ray_cast_range_image.cc
  ray_cast_strip_table.cc
  ray_caster.cc
  reference_field.cc
  resampling.cc
  sample_init.cc
  sample_mode.cc
  scan_lines.cc
  scan_match_field.cc
  scan_registration.cc
  similarity_asf.cc
  similarity_baselines.cc
  similarity_risf.cc
  status_measures.cc
)
target_include_directories(dsloc_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dsloc_core PUBLIC Eigen3::Eigen opencv_core opencv_imgproc
                      PRIVATE dsloc_warnings)

add_subdirectory(petri)
add_subdirectory(planning)
add_subdirectory(io)
