include(GoogleTest)

# Test support: finding and decoding ../shared/reference (tests skip with a message without it).
add_library(swath_test_support INTERFACE)
target_include_directories(swath_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(swath_test_support INTERFACE nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(swath_test_support INTERFACE
  SWATH_SHARED_DIR="${SWATH_SHARED_DIR}"
  SWATH_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")

# One gtest executable per layer, mirroring the source tree.
foreach(layer kernels io engine)
  file(GLOB_RECURSE layer_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp")
  if(NOT layer_tests)
    continue()
  endif()
  add_executable(swath_${layer}_tests ${layer_tests})
  target_link_libraries(swath_${layer}_tests PRIVATE swath::${layer} swath_test_support
                        GTest::gtest_main GTest::gmock)
  swath_set_warnings(swath_${layer}_tests)
  gtest_discover_tests(swath_${layer}_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${layer})
endforeach()

# kernels/ may see only the standard library and Eigen.
add_test(NAME layering.kernels_only_std_and_eigen
  COMMAND ${CMAKE_COMMAND}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DKERNELS_DIR=${CMAKE_SOURCE_DIR}/kernels
    -DEIGEN_DIR=${EIGEN3_INCLUDE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_kernels_layering.cmake)
set_tests_properties(layering.kernels_only_std_and_eigen PROPERTIES LABELS layering)

# cmake --install, then a separate project builds and runs against the installed package.
add_test(NAME install.find_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_install.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES LABELS install TIMEOUT 600)
add_subdirectory(fuzz)
