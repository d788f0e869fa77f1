cmake_minimum_required(VERSION 3.25)
project(swath VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Planetary camera geometry at raster scale")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(SWATH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SWATH_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(SWATH_SANITIZE OFF CACHE STRING
    "Sanitizers: ON (or address) for AddressSanitizer + UndefinedBehaviorSanitizer, thread for ThreadSanitizer")
set_property(CACHE SWATH_SANITIZE PROPERTY STRINGS OFF ON address thread)
option(SWATH_NATIVE "Build for this machine's instruction set (-march=native)" OFF)
set(SWATH_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Reference data (isds/, reference/); tests that need it skip when it is absent")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(SwathTargets)

if(SWATH_SANITIZE STREQUAL "thread")
  # The engine's and the pipelines' threads (oneTBB workers, the interruption watcher). oneTBB
  # and GDAL themselves are not instrumented, so TSan sees their synchronisation only in part.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(SWATH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# -march=native lets the distortion solvers' lane loops vectorise with AVX-512 masks. Results
# stay those of the default build: no FMA contraction (g++ contracts a*b+c by default, even with
# -std=c++20), and -fno-trapping-math only lets g++ compute both arms of a select, which the
# lane loops do anyway. Off by default: a binary built so runs only on machines like this one.
# g++ contracts a*b+c into FMA in C++ even in ISO mode; off, the batch and scalar faces (and
# builds for different machines) round alike.
add_compile_options(-ffp-contract=off)
if(SWATH_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Highway's dynamic dispatch: the batch kernels run at the SIMD width of the CPU they run on.
find_package(hwy 1.0 CONFIG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)

# Python: Debian's interpreter, whose packages (python3-numpy, pybind11-dev) the module is
# built and tested with, unless the caller names another; on by default when it is found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
set(swath_python_default OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(swath_python_default ON)
endif()
option(SWATH_BUILD_PYTHON "Build the Python module (import swath; pybind11 and NumPy)"
       ${swath_python_default})
set(SWATH_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE PATH
    "Where cmake --install puts the swath package (relative to the prefix: Debian's layout)")

# The dependency arrow, one layer a folder: engine -> io -> kernels. The workloads of
# `swath bench` and `swath check` sit on top of the engine, beside the benchmarks.
add_subdirectory(kernels)
add_subdirectory(io)
add_subdirectory(engine)
add_subdirectory(bench/workloads)
if(SWATH_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "SWATH_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev) and Python 3's "
                        "headers (python3-dev)")
  endif()
  add_subdirectory(engine/python)
endif()

if(SWATH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(SWATH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(SwathInstall)
