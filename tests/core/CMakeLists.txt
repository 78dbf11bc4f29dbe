# Unit tests of core/, mirroring its folders; one program for the algorithm libraries.
dsloc_add_test(dsloc_core_tests SANITIZE
  SOURCES
    common/pose2_test.cc
    common/random_test.cc
    common/range_check_test.cc
    common/word_hash_test.cc
    features/feature_map_test.cc
    filter/motion_model_test.cc
    filter/particle_filter_test.cc
    filter/resampling_test.cc
    filter/sample_init_test.cc
    filter/sample_mode_test.cc
    map/occupancy_grid_test.cc
    matching/global_scan_matcher_test.cc
    matching/scan_odometry_test.cc
    raycast/grid_walk_test.cc
    raycast/ray_cast_exact_test.cc
    raycast/march_test.cc
    raycast/fan_rays_test.cc
    raycast/walk_batch_test.cc
    raycast/ray_cast_marching_test.cc
    raycast/ray_cast_range_image_test.cc
    raycast/ray_cast_strip_table_test.cc
    sensor_model/similarity_test.cc
    status/status_measures_test.cc
  LIBS dsloc_core)

# The localizer needs the built-in localization net (dsloc_core_io's LoadLocalizationNet).
dsloc_add_test(dsloc_localizer_tests
  SOURCES
    localizer/ambiguity_check_test.cc
    localizer/blind_scan_test.cc
    localizer/central_claim_test.cc
    localizer/discrete_status_localizer_test.cc
    localizer/estimate_refinement_test.cc
    localizer/localizer_keys_test.cc
    localizer/localizer_places_test.cc
    localizer/lost_detector_test.cc
    localizer/random_samples_test.cc
    localizer/re_registration_test.cc
  LIBS dsloc_core dsloc_core_io)

dsloc_add_test(dsloc_map_building_tests SANITIZE
  SOURCES
    mapping/certainty_tiles_test.cc
    mapping/end_point_agreement_test.cc
    mapping/himm_test.cc
    mapping/loop_closure_test.cc
    mapping/map_builder_test.cc
    mapping/reference_field_test.cc
    mapping/scan_match_field_test.cc
    pose_graph/pose_graph_2d_test.cc
  LIBS dsloc_core)

add_subdirectory(io)
add_subdirectory(petri)
add_subdirectory(planning)
