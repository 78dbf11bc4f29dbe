# tools/: the dsloc command-line program and the benchmarks.
if(DSLOC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
