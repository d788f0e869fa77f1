# A libFuzzer target over the strict ISD reader (and the seed getters), built with clang++ when
# one that supports -fsanitize=fuzzer is installed, and run for a bounded time by a ctest with
# the label `fuzz`. The rest of the build may use any compiler: the fuzzer is compiled by its
# own command from the io sources it needs.

find_program(SWATH_FUZZ_CXX NAMES clang++ clang++-14 DOC "clang++ with libFuzzer, for tests/fuzz")
set(SWATH_FUZZ_SECONDS 60 CACHE STRING "The longest each fuzz ctest runs its fuzzer (s)")
# The seed fixes libFuzzer's own choices, not the whole run: the values its comparison tracing
# feeds back include pointers, which address randomisation moves, so two runs of one seed try
# different inputs after the first few hundred. What reproduces a failure is its input: each
# one found goes into regressions/, whose files every run tries first. SWATH_FUZZ_SEED=0 draws
# a new seed each run, to explore.
set(SWATH_FUZZ_SEED 20261217 CACHE STRING "libFuzzer's -seed for the fuzz ctests (0: random)")
set(SWATH_FUZZ_RUNS 3000 CACHE STRING "How many inputs each fuzz ctest tries at most (-1: no limit)")
if(NOT SWATH_FUZZ_CXX)
  message(STATUS "ISD fuzzer: no clang++ found, not built")
  return()
endif()

set(flags -std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=all)
set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe)
file(WRITE ${probe_dir}/probe.cpp
     "#include <cstddef>\n#include <cstdint>\n"
     "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
execute_process(COMMAND ${SWATH_FUZZ_CXX} ${flags} ${probe_dir}/probe.cpp -o ${probe_dir}/probe
                RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
if(NOT probe_result EQUAL 0)
  message(STATUS "ISD fuzzer: ${SWATH_FUZZ_CXX} cannot link -fsanitize=fuzzer, not built")
  return()
endif()
message(STATUS "ISD fuzzer: built with ${SWATH_FUZZ_CXX}")

# The reader, the getters and the text helpers, and the kernels files they use.
file(GLOB io_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/io/src/isd_*.cpp)
set(sources ${CMAKE_CURRENT_SOURCE_DIR}/isd_fuzzer.cpp ${io_sources}
            ${PROJECT_SOURCE_DIR}/io/src/text.cpp ${PROJECT_SOURCE_DIR}/io/src/error_text.cpp
            ${PROJECT_SOURCE_DIR}/kernels/src/distortion_catalog.cpp
            ${PROJECT_SOURCE_DIR}/kernels/src/rotation.cpp)
file(GLOB headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/io/src/*.h
     ${PROJECT_SOURCE_DIR}/io/include/swath/*.h ${PROJECT_SOURCE_DIR}/kernels/include/swath/*.h
     ${PROJECT_SOURCE_DIR}/tests/io/isd_test_isds.h
     ${CMAKE_CURRENT_SOURCE_DIR}/one_line_error.h)
# Header-only dependencies, minus the compiler's own /usr/include (an -isystem for it would break
# the standard library's #include_next).
set(system_includes)
foreach(dependency nlohmann_json::nlohmann_json Eigen3::Eigen)
  get_target_property(dirs ${dependency} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    list(APPEND system_includes ${dirs})
  endif()
endforeach()
list(REMOVE_DUPLICATES system_includes)
list(REMOVE_ITEM system_includes /usr/include)
list(TRANSFORM system_includes PREPEND -isystem)
set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/isd_fuzzer)
add_custom_command(
  OUTPUT ${fuzzer}
  COMMAND ${SWATH_FUZZ_CXX} ${flags}
          -I${PROJECT_SOURCE_DIR}/io/include -I${PROJECT_SOURCE_DIR}/io/src
          -I${PROJECT_SOURCE_DIR}/kernels/include -I${PROJECT_SOURCE_DIR}/tests/io
          ${system_includes}
          ${sources} -o ${fuzzer}
  DEPENDS ${sources} ${headers}
  COMMAND_EXPAND_LISTS
  COMMENT "Building the ISD fuzzer with ${SWATH_FUZZ_CXX}")
add_custom_target(swath_isd_fuzzer ALL DEPENDS ${fuzzer})

add_test(NAME fuzz.isd_reader
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=${fuzzer}
    -DCORPUS=${CMAKE_CURRENT_BINARY_DIR}/corpus
    -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/isd
    -DSHARED_DIR=${SWATH_SHARED_DIR}
    -DSECONDS=${SWATH_FUZZ_SECONDS}
    -DSEED=${SWATH_FUZZ_SEED}
    -DRUNS=${SWATH_FUZZ_RUNS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_isd_fuzzer.cmake)
set_tests_properties(fuzz.isd_reader PROPERTIES LABELS fuzz TIMEOUT 600)

# The raster fuzzer: hostile rasters through RasterReader and DemSurface::fromFile (the readers
# behind every raster command), compiled with their io, kernels and surface sources and linked
# to the system's GDAL and oneTBB (DemSurface keeps its tiles per thread).
set(raster_sources ${CMAKE_CURRENT_SOURCE_DIR}/raster_fuzzer.cpp)
foreach(source io/src/raster_reader.cpp io/src/raster_writer.cpp io/src/gdal_support.cpp
               io/src/error_text.cpp io/src/srs.cpp
               io/src/progress.cpp io/src/interruption.cpp io/src/output_file.cpp
               io/src/stale_temporaries.cpp
               kernels/src/geo_transform.cpp engine/src/surface/dem_surface.cpp
               engine/src/surface/dem_grid.cpp)
  list(APPEND raster_sources ${PROJECT_SOURCE_DIR}/${source})
endforeach()
file(GLOB engine_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/include/swath/surface/*.h)
get_target_property(gdal_includes GDAL::GDAL INTERFACE_INCLUDE_DIRECTORIES)
set(gdal_system_includes ${gdal_includes})
list(REMOVE_ITEM gdal_system_includes /usr/include)
list(TRANSFORM gdal_system_includes PREPEND -isystem)
set(raster_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/raster_fuzzer)
add_custom_command(
  OUTPUT ${raster_fuzzer}
  COMMAND ${SWATH_FUZZ_CXX} ${flags}
          -I${PROJECT_SOURCE_DIR}/io/include -I${PROJECT_SOURCE_DIR}/io/src
          -I${PROJECT_SOURCE_DIR}/kernels/include -I${PROJECT_SOURCE_DIR}/engine/include
          ${system_includes} ${gdal_system_includes}
          ${raster_sources} $<TARGET_LINKER_FILE:GDAL::GDAL> $<TARGET_LINKER_FILE:TBB::tbb> -lpthread
          -o ${raster_fuzzer}
  DEPENDS ${raster_sources} ${headers} ${engine_headers}
  COMMAND_EXPAND_LISTS
  COMMENT "Building the raster fuzzer with ${SWATH_FUZZ_CXX}")
add_custom_target(swath_raster_fuzzer ALL DEPENDS ${raster_fuzzer})

add_test(NAME fuzz.raster_inputs
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=${raster_fuzzer}
    -DCORPUS=${CMAKE_CURRENT_BINARY_DIR}/raster_corpus
    -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/raster
    -DSECONDS=${SWATH_FUZZ_SECONDS}
    -DSEED=${SWATH_FUZZ_SEED}
    -DRUNS=${SWATH_FUZZ_RUNS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_raster_fuzzer.cmake)
set_tests_properties(fuzz.raster_inputs PROPERTIES LABELS fuzz TIMEOUT 600)
