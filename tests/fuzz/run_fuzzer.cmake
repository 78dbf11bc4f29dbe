# Runs one fuzz target for SECONDS on a fresh copy of its seed corpus under WORK (the seeds and the
# source tree are never written) and fails when it finds a crash, a leak, a timeout or an OOM; the
# input that did it is kept in WORK/artifacts/.
# cmake -DFUZZER=exe -DSEEDS=dir -DWORK=dir -DSECONDS=n -P run_fuzzer.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts ${WORK}/tmp)
file(GLOB seeds ${SEEDS}/*)
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
set(ENV{TMPDIR} ${WORK}/tmp)
# -timeout: seconds one input may take; -rss_limit_mb: memory of the process (each input's
# allocations too, -malloc_limit_mb defaults to it).
execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048
          -print_final_stats=1 -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (${rc}); the input is in ${WORK}/artifacts/")
endif()
