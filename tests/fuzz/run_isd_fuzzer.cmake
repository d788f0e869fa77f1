# Runs the ISD fuzzer for RUNS inputs from SEED (at most SECONDS) on a fresh corpus: the
# generated ISDs (JSON and MessagePack), every input that once failed (REGRESSIONS) and, when
# SHARED_DIR/isds exists, every real ISD. Fails on any crash, leak, sanitizer report or error
# that is not one printable line.

file(REMOVE_RECURSE ${CORPUS})
file(MAKE_DIRECTORY ${CORPUS})
execute_process(COMMAND ${FUZZER} -swath_write_seeds=${CORPUS} RESULT_VARIABLE seeds_result)
if(NOT seeds_result EQUAL 0)
  message(FATAL_ERROR "writing the generated seeds failed: ${seeds_result}")
endif()
file(GLOB regressions ${REGRESSIONS}/*)
if(regressions)
  file(COPY ${regressions} DESTINATION ${CORPUS})
endif()
if(EXISTS ${SHARED_DIR}/isds)
  file(GLOB isds ${SHARED_DIR}/isds/*.json)
  file(COPY ${isds} DESTINATION ${CORPUS})
else()
  message(STATUS "no ${SHARED_DIR}/isds: fuzzing from the generated seeds only")
endif()
# Inputs up to 64 KiB: the large real ISDs are cut there, which still exercises the parser's
# errors, while whole small ISDs exercise the reader.
execute_process(
  COMMAND ${FUZZER} ${CORPUS} -seed=${SEED} -runs=${RUNS} -max_total_time=${SECONDS} -max_len=65536 -timeout=20
          -artifact_prefix=${CORPUS}/../
          -rss_limit_mb=2048 -print_final_stats=1
  RESULT_VARIABLE fuzz_result)
if(NOT fuzz_result EQUAL 0)
  message(FATAL_ERROR "the ISD fuzzer found a failure (exit ${fuzz_result}); see the crash-* file")
endif()
