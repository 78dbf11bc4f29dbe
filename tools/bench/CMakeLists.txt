# Google Benchmark programs. Speed is measured here, never in timed unit tests.
# dsloc_add_benchmark(NAME SOURCES ... LIBS ...)
find_package(benchmark REQUIRED)
function(dsloc_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark dsloc_warnings)
endfunction()
