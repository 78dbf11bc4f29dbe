# dsloc_test_support: helpers every test program may use (header-only): pose matchers, input
# files, localizer steps, running the dsloc program, sweep fixtures, and the synthetic worlds of dsloc_synthetic.
add_library(dsloc_test_support INTERFACE)
target_sources(dsloc_test_support INTERFACE
  FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}
  FILES
    cli_run.h
    input_files.h
    known_start_localizer.h
    localizer_steps.h
    pose_matchers.h
    range_error.h
    sweep_fixture.h
    synthetic_hall.h
    synthetic_scan.h
    test_rooms.h)
target_include_directories(dsloc_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dsloc_test_support INTERFACE dsloc_synthetic dsloc_core_io GTest::gtest
                      GTest::gmock)
