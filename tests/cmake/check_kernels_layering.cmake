# Proves that kernels/ compiles with nothing but the C++ standard library, Eigen and Highway
# (the batch kernels' SIMD dispatch): every source and header of kernels/ is preprocessed with
# only kernels/include, kernels/src (the lane files' own headers), Eigen and Highway on the
# include path, and every header it pulls in must come from kernels/, Eigen, Highway, or the
# compiler's and C library's own headers. A stray #include <nlohmann/json.hpp>, <gdal.h> or
# <tbb/...> fails here, and so does Highway in a public header of kernels/include.
file(GLOB_RECURSE files "${KERNELS_DIR}/src/*.cpp" "${KERNELS_DIR}/include/swath/*.h")
if(NOT files)
  message(FATAL_ERROR "no kernels sources found under ${KERNELS_DIR}")
endif()

set(allowed_prefixes
  "${KERNELS_DIR}/"
  "${EIGEN_DIR}/"
  "${HWY_DIR}/hwy/"
  "/usr/include/c++/"
  "/usr/include/x86_64-linux-gnu/"
  "/usr/include/aarch64-linux-gnu/"
  "/usr/include/linux/"
  "/usr/include/asm-generic/"
  "/usr/lib/gcc/")

foreach(file IN LISTS files)
  execute_process(
    COMMAND ${CXX} -std=c++20 -x c++ -M -I${KERNELS_DIR}/include -I${KERNELS_DIR}/src
            -I${EIGEN_DIR} -I${HWY_DIR} ${file}
    RESULT_VARIABLE rc OUTPUT_VARIABLE deps ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${file} does not compile with only the standard library and Eigen:\n${err}")
  endif()
  string(REPLACE "\\\n" " " deps "${deps}")
  string(REGEX REPLACE "^[^:]*:" "" deps "${deps}")
  separate_arguments(deps UNIX_COMMAND "${deps}")
  foreach(dep IN LISTS deps)
    file(REAL_PATH "${dep}" real)
    if(file MATCHES "/include/swath/" AND real MATCHES "/hwy/")
      message(FATAL_ERROR "${file} is a public header and includes Highway (${real}): keep it in kernels/src")
    endif()
    set(ok FALSE)
    foreach(prefix IN LISTS allowed_prefixes)
      file(REAL_PATH "${prefix}" real_prefix)
      string(FIND "${real}" "${real_prefix}/" at)
      if(at EQUAL 0)
        set(ok TRUE)
      endif()
    endforeach()
    # The C library's own headers sit directly in /usr/include.
    get_filename_component(dir "${real}" DIRECTORY)
    if(dir STREQUAL "/usr/include")
      set(ok TRUE)
    endif()
    if(NOT ok)
      message(FATAL_ERROR "${file} includes ${real}, which is neither the standard library nor Eigen")
    endif()
  endforeach()
endforeach()
list(LENGTH files count)
message(STATUS "kernels layering: ${count} files use only the standard library, Eigen and Highway")
