dsloc_add_test(dsloc_core_io_tests
  SOURCES
    map_server_test.cc
    yaml_map_test.cc
  LIBS dsloc_core_io)
