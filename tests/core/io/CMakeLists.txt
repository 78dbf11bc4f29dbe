dsloc_add_test(dsloc_core_io_tests
  SOURCES
    yaml_map_test.cc
  LIBS dsloc_core_io)
