# Google Benchmark programs. Speed is measured here, never in timed unit tests. Benchmarks link
# libraries only (never tools/*.cc or tests/).
# dsloc_add_benchmark(NAME SOURCES ... LIBS ...)
find_package(benchmark REQUIRED)
function(dsloc_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark dsloc_warnings)
endfunction()
dsloc_add_benchmark(core_ray_cast_bench SOURCES core_ray_cast_bench.cc LIBS dsloc_core dsloc_synthetic)

dsloc_add_benchmark(dsloc_sim_bench SOURCES sim_bench.cc LIBS dsloc_sim)
target_compile_definitions(dsloc_sim_bench PRIVATE DSLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dsloc_add_benchmark(core_filter_update_bench SOURCES core_filter_update_bench.cc
                    LIBS dsloc_core dsloc_synthetic)

dsloc_add_benchmark(render_bench SOURCES render_bench.cc LIBS dsloc_scenario_render)
target_compile_definitions(render_bench PRIVATE DSLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

dsloc_add_benchmark(dsloc_scenario_bench SOURCES scenario_bench.cc LIBS dsloc_scenarios)
target_compile_definitions(dsloc_scenario_bench PRIVATE DSLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

dsloc_add_benchmark(core_map_bench SOURCES map_bench.cc LIBS dsloc_mapping dsloc_core_io)
target_compile_definitions(core_map_bench PRIVATE DSLOC_DATASETS_DIR="${DSLOC_DATASETS_DIR}")
