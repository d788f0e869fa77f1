# Pure mathematics: the C++ standard library, Eigen and Highway, nothing else (tests/cmake checks
# it). Highway is private: no public header of kernels/ includes it.
swath_add_layer(kernels)
target_link_libraries(swath_kernels PUBLIC Eigen3::Eigen PRIVATE hwy::hwy)
# The per-target lane files re-include themselves through Highway's foreach_target.h by their
# path under src/ ("simd/....cpp").
target_include_directories(swath_kernels PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# SSSE3 is left out of the dispatch (a CPU with SSSE3 but no SSE4.2 runs the baseline): one
# fewer compilation of every lane file.
target_compile_definitions(swath_kernels PRIVATE HWY_DISABLED_TARGETS=HWY_SSSE3)
# errno is never read; without it g++ can vectorise loops that take square roots.
target_compile_options(swath_kernels PRIVATE -fno-math-errno)
