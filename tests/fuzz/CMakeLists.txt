# libFuzzer targets of every input parser (DSLOC_BUILD_FUZZERS, clang only: -fsanitize=fuzzer).
# One program per parser, each a CTest `fuzz.<target>` (label `fuzz`) that fuzzes it for
# DSLOC_FUZZ_SECONDS on a copy of its seed corpus (fuzz_seeds.cmake; docs/fuzzing.md).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles([[
  #include <cstddef>
  #include <cstdint>
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] DSLOC_HAS_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT DSLOC_HAS_LIBFUZZER)
  message(WARNING "DSLOC_BUILD_FUZZERS: ${CMAKE_CXX_COMPILER_ID} has no -fsanitize=fuzzer "
                  "(use clang, e.g. the fuzz preset); the fuzz targets are not built")
  return()
endif()

set(DSLOC_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz.<target> test fuzzes")
include(fuzz_seeds.cmake)
set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set(mine ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
file(REMOVE_RECURSE ${seeds})

add_library(dsloc_fuzz_files STATIC fuzz_files.cc)
target_include_directories(dsloc_fuzz_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dsloc_fuzz_files PRIVATE dsloc_core_io dsloc_warnings)

# dsloc_add_fuzzer(NAME SOURCE LIBS ...): the program NAME_fuzz and its test fuzz.NAME, seeded
# from ${seeds}/NAME.
function(dsloc_add_fuzzer name source)
  add_executable(${name}_fuzz ${source})
  target_link_libraries(${name}_fuzz PRIVATE dsloc_fuzz_files ${ARGN} dsloc_warnings)
  target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(dsloc_sanitize_targets ${name}_fuzz)
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}_fuzz> -DSEEDS=${seeds}/${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/runs/${name}
                   -DSECONDS=${DSLOC_FUZZ_SECONDS} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  math(EXPR timeout "${DSLOC_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endfunction()

file(GLOB scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*/*.yaml)
list(FILTER scenario_files EXCLUDE REGEX "/scenarios/sweeps/")
file(GLOB sweep_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/sweeps/*.yaml)
file(GLOB world_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sim/worlds/*.yaml)
file(GLOB robot_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.yaml)

dsloc_fuzz_scenario_seeds(${seeds}/scenario ${scenario_files})
dsloc_fuzz_copy_seeds(${seeds}/scenario ${mine}/scenario/loop_room ${mine}/scenario/sim_bitmap)
dsloc_add_fuzzer(scenario scenario_fuzz.cc dsloc_scenarios)

dsloc_fuzz_copy_seeds(${seeds}/world ${world_files} ${mine}/world/room.yaml
                      ${mine}/world/bitmap_room)
dsloc_add_fuzzer(world world_fuzz.cc dsloc_sim)

dsloc_fuzz_copy_seeds(${seeds}/robot ${robot_files} ${mine}/robot/bot.yaml)
dsloc_add_fuzzer(robot robot_fuzz.cc dsloc_robots)

dsloc_fuzz_copy_seeds(${seeds}/map_server ${mine}/map_server/binary_4x4
                      ${mine}/map_server/ascii_3x2)
dsloc_add_fuzzer(map_server map_server_fuzz.cc dsloc_core_io)

dsloc_fuzz_copy_seeds(${seeds}/carmen_log ${mine}/carmen_log/aces_head.log
                      ${mine}/carmen_log/freiburg079_params.log
                      ${mine}/carmen_log/orebro_head.log ${mine}/carmen_log/inline_messages.log)
dsloc_fuzz_gzip_seed(${seeds}/carmen_log ${mine}/carmen_log/inline_messages.log)
dsloc_add_fuzzer(carmen_log carmen_log_fuzz.cc dsloc_core_io)

dsloc_fuzz_copy_seeds(${seeds}/petri_net ${PROJECT_SOURCE_DIR}/core/petri/localization_net.yaml
                      ${mine}/petri_net/small.yaml)
dsloc_add_fuzzer(petri_net petri_net_fuzz.cc dsloc_core_io)

dsloc_fuzz_sweep_seeds(${seeds}/sweep_spec ${sweep_files})
dsloc_fuzz_copy_seeds(${seeds}/sweep_spec ${mine}/sweep_spec/grid_list_room)
dsloc_add_fuzzer(sweep_spec sweep_spec_fuzz.cc dsloc_sweep)
