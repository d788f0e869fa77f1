# Compiles each of SOURCES as the kernels library does (-O3) with g++'s vectoriser report and
# fails unless at least EXPECT loops of each file were vectorised: the batch kernels that are
# not explicit SIMD lanes (kernels/src/simd) must stay plain loops that g++ turns into SIMD.
foreach(source IN LISTS SOURCES)
  execute_process(
    COMMAND ${CXX} -std=c++20 -O3 -fno-math-errno -ffp-contract=off -I${KERNELS_DIR}/include
            -I${EIGEN_DIR} -fopt-info-vec-optimized -c ${KERNELS_DIR}/src/${source} -o /dev/null
    RESULT_VARIABLE rc ERROR_VARIABLE report OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${source} did not compile:\n${report}")
  endif()
  string(REGEX MATCHALL "optimized: loop vectorized" hits "${report}")
  list(LENGTH hits count)
  if(count LESS EXPECT)
    message(FATAL_ERROR "${source}: ${count} loops vectorised, expected ${EXPECT}:\n${report}")
  endif()
  message(STATUS "${source}: ${count} loops vectorised")
endforeach()
