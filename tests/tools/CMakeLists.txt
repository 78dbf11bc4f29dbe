dsloc_add_test(dsloc_cli_tests
  SOURCES
    cli_keys_test.cc
    cli_net_test.cc
    cli_run_artifacts_test.cc
    cli_run_determinism_test.cc
    cli_run_junit_test.cc
    cli_run_seeds_test.cc
    cli_run_test.cc
    cli_sim_test.cc
  LIBS dsloc_core nlohmann_json::nlohmann_json pugixml::pugixml opencv_videoio)
target_compile_definitions(dsloc_cli_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_cli_tests dsloc)

# dsloc sweep: CLI tests; shards through GNU parallel and through a single-node Slurm (exit 77:
# skipped, with the reason in the test output); every shipped sweep spec must validate.
dsloc_add_test(dsloc_cli_sweep_tests SOURCES cli_sweep_test.cc cli_sweep_report_test.cc LIBS dsloc_core SQLite::SQLite3)
target_compile_definitions(dsloc_cli_sweep_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_cli_sweep_tests dsloc)
foreach(script IN ITEMS sweep_parallel sweep_slurm)
  add_test(NAME ${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}_test.sh
           $<TARGET_FILE:dsloc> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${script})
  set_tests_properties(${script} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
endforeach()
file(GLOB dsloc_sweep_specs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/sweeps/*.yaml)
foreach(spec IN LISTS dsloc_sweep_specs)
  get_filename_component(name ${spec} NAME_WE)
  add_test(NAME sweep_spec.${name} COMMAND dsloc sweep plan ${spec})
endforeach()

# dsloc map build/compare and replay: bad input and the simulated Fig. 5 experiment.
dsloc_add_test(dsloc_cli_map_tests SOURCES cli_carmen_test.cc cli_map_test.cc LIBS dsloc_core ZLIB::ZLIB)
target_compile_definitions(dsloc_cli_map_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_cli_map_tests dsloc)
dsloc_add_test(dsloc_cli_map_real_log_tests SOURCES cli_map_real_log_test.cc LIBS dsloc_core)
target_compile_definitions(dsloc_cli_map_real_log_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_cli_map_real_log_tests dsloc)
dsloc_add_test(dsloc_cli_replay_real_log_tests SOURCES cli_replay_real_log_test.cc LIBS dsloc_core)
target_compile_definitions(dsloc_cli_replay_real_log_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_cli_replay_real_log_tests dsloc)

# Golden fingerprints of every shipped scenario (closed loop, sim, map build, replay).
dsloc_add_test(dsloc_golden_tests SOURCES golden_trace_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(dsloc_golden_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_golden_tests dsloc)

# --mcap: byte-identical files and bad input (mcap_cli); the files read by the official
# @mcap/core reader (mcap_check, exit 77: skipped without node or the packages).
foreach(script IN ITEMS mcap_cli mcap_check)
  add_test(NAME ${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}_test.sh
           $<TARGET_FILE:dsloc> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${script})
  set_tests_properties(${script} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()

# tools/bench/scaling_plots.sh on the benchmarks of this build (--quick: the pipeline, not speed).
if(DSLOC_BUILD_BENCHMARKS)
  add_test(NAME scaling_plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/scaling_plots_test.sh
           ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scaling_plots)
  set_tests_properties(scaling_plots PROPERTIES TIMEOUT 300)
endif()

# The bad-input regression table (>= 150 rows, counts per class printed by one test).
dsloc_add_test(dsloc_bad_input_tests
  SOURCES
    bad_input_base.cc
    bad_input_cap_cases.cc
    bad_input_carmen_cases.cc
    bad_input_file_cases.cc
    bad_input_output_cases.cc
    bad_input_render_cases.cc
    bad_input_scenario_cases.cc
    bad_input_size_cases.cc
    bad_input_table_test.cc)
target_compile_definitions(dsloc_bad_input_tests PRIVATE DSLOC_CLI="$<TARGET_FILE:dsloc>")
add_dependencies(dsloc_bad_input_tests dsloc)
