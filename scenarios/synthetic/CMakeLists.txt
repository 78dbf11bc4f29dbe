# dsloc_synthetic: procedural worlds (the paper's 10 m x 35 m hall), simulated scans and
# ray-caster error statistics, header-only; shared by the tests and the benchmarks.
add_library(dsloc_synthetic INTERFACE)
target_sources(dsloc_synthetic INTERFACE
  FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}
  FILES range_error.h synthetic_hall.h synthetic_scan.h)
target_include_directories(dsloc_synthetic INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dsloc_synthetic INTERFACE dsloc_core)
add_library(dsloc::synthetic ALIAS dsloc_synthetic)
