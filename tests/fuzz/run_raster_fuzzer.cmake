# Runs the raster fuzzer for RUNS inputs from SEED (at most SECONDS) on a fresh corpus of its
# own seeds (small GeoTIFFs and structured VRT descriptions) and every input that once failed
# (REGRESSIONS, when there is one). Fails on any crash, leak, sanitizer report or error that is
# not one line.

file(REMOVE_RECURSE ${CORPUS})
file(MAKE_DIRECTORY ${CORPUS})
execute_process(COMMAND ${FUZZER} -swath_write_seeds=${CORPUS} RESULT_VARIABLE seeds_result)
if(NOT seeds_result EQUAL 0)
  message(FATAL_ERROR "writing the seeds failed: ${seeds_result}")
endif()
file(GLOB regressions ${REGRESSIONS}/*)
if(regressions)
  file(COPY ${regressions} DESTINATION ${CORPUS})
endif()
execute_process(
  COMMAND ${FUZZER} ${CORPUS} -seed=${SEED} -runs=${RUNS} -max_total_time=${SECONDS} -max_len=16384 -timeout=30
          -artifact_prefix=${CORPUS}/../raster- -rss_limit_mb=2048 -print_final_stats=1
  RESULT_VARIABLE fuzz_result)
if(NOT fuzz_result EQUAL 0)
  message(FATAL_ERROR "the raster fuzzer found a failure (exit ${fuzz_result}); see the raster-crash-* file")
endif()
