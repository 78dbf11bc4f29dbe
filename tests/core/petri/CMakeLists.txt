dsloc_add_test(dsloc_petri_tests SANITIZE
  SOURCES
    firing_test.cc
    localization_net_test.cc
    marking_test.cc
    net_state_test.cc
    petri_net_test.cc
  LIBS dsloc_core dsloc_core_io)
