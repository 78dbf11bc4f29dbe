dsloc_add_test(dsloc_core_io_tests SANITIZE
  SOURCES
    atomic_file_test.cc
    feature_map_io_test.cc
    map_server_test.cc
    petri_net_dot_test.cc
    png_image_test.cc
    petri_net_pnml_test.cc
    petri_net_yaml_test.cc
    yaml_map_test.cc
  LIBS dsloc_core_io pugixml::pugixml PNG::PNG)
dsloc_add_test(dsloc_carmen_log_tests SANITIZE
  SOURCES carmen_log_test.cc carmen_report_test.cc
  LIBS dsloc_core_io ZLIB::ZLIB)
dsloc_add_test(dsloc_mcap_tests SANITIZE
  SOURCES mcap/writer_reader_test.cc
  LIBS dsloc_mcap)
