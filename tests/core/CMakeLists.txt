dsloc_add_test(dsloc_core_tests
  SOURCES
    central_claim_test.cc
    feature_map_test.cc
    motion_model_test.cc
    occupancy_grid_test.cc
    particle_filter_test.cc
    pose2_test.cc
    random_test.cc
    ray_cast_exact_test.cc
    ray_cast_marching_test.cc
    ray_cast_range_image_test.cc
    ray_cast_strip_table_test.cc
    resampling_test.cc
    sample_mode_test.cc
    similarity_test.cc
    status_measures_test.cc
  LIBS dsloc_core)

add_subdirectory(io)
add_subdirectory(petri)
add_subdirectory(planning)
dsloc_add_test(dsloc_map_building_tests
  SOURCES
    certainty_tiles_test.cc
    himm_test.cc
    map_builder_test.cc
    reference_field_test.cc
    scan_match_field_test.cc
  LIBS dsloc_core)
# The localizer needs the built-in localization net (dsloc_core_io's LoadLocalizationNet).
dsloc_add_test(dsloc_localizer_tests
  SOURCES discrete_status_localizer_test.cc
  LIBS dsloc_core dsloc_core_io)
