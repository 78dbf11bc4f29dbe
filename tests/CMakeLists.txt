# Unit and integration tests; the tree mirrors the sources (tests/core/... tests core/...).
# dsloc_add_test(NAME [SANITIZE] SOURCES ... LIBS ... [LABELS ...]) makes one GoogleTest program
# registered with CTest (LABELS, e.g. `long`, go on every test case it discovers). SANITIZE puts
# the label `sanitize` on its cases too and the program into dsloc_sanitize_targets: the fast
# tests the fuzz preset runs under ASan + UBSan (docs/fuzzing.md says which and why).
add_custom_target(dsloc_sanitize_targets)
function(dsloc_add_test name)
  cmake_parse_arguments(ARG "SANITIZE" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} dsloc_test_support GTest::gtest GTest::gmock
                        GTest::gtest_main dsloc_warnings)
  target_compile_definitions(${name} PRIVATE
    DSLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DSLOC_DATASETS_DIR="${DSLOC_DATASETS_DIR}"
    DSLOC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels ${ARG_LABELS})
  if(ARG_SANITIZE)
    list(APPEND labels sanitize)
    add_dependencies(dsloc_sanitize_targets ${name})
  endif()
  if(ARG_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS "${labels}")
  elseif(labels)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${labels}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(robots)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(tools)
add_subdirectory(install)
add_subdirectory(layering)
if(DSLOC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
