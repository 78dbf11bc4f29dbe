dsloc_add_test(dsloc_cli_tests
  SOURCES
    cli_net_test.cc
    cli_run_test.cc
    cli_sim_test.cc
  LIBS dsloc_core)
target_compile_definitions(dsloc_cli_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_cli_tests dsloc)

# dsloc map build/compare and replay (issue 5): bad input and the simulated Fig. 5 experiment.
dsloc_add_test(dsloc_cli_map_tests SOURCES cli_map_test.cc LIBS dsloc_core ZLIB::ZLIB)
target_compile_definitions(dsloc_cli_map_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_cli_map_tests dsloc)
