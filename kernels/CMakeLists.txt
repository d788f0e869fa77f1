# Pure mathematics: the C++ standard library, Eigen and Highway, nothing else (tests/cmake checks
# it). Highway is private: no public header of kernels/ includes it.
swath_add_layer(kernels)
target_link_libraries(swath_kernels PUBLIC Eigen3::Eigen PRIVATE hwy::hwy)
# The per-target lane files re-include themselves through Highway's foreach_target.h by their
# path under src/ ("simd/....cpp").
target_include_directories(swath_kernels PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# SSSE3 is left out of the dispatch (a CPU with SSSE3 but no SSE4.2 runs the baseline): one
# fewer compilation of every lane file.
# An unoptimised build (Debug, and so scripts/sanitize's) keeps only the 128-bit targets. The
# models' formula templates are instantiated outside Highway's per-target region, without the
# target's attribute, and only HWY_FLATTEN inlines them into the AVX2 / AVX-512 functions; at
# -O0 g++ does not, and a 256- or 512-bit vector passed between a function with the target's
# attribute and one without goes by two ABIs. The TSan build showed it: a corrupted stack
# pointer, and frame-camera lookup tables of the image centre (SWATH_SIMD=sse4: correct).
# SSE4 and the baseline pass 128-bit vectors alike.
target_compile_definitions(swath_kernels PRIVATE
  "HWY_DISABLED_TARGETS=$<IF:$<CONFIG:Debug>,(HWY_SSSE3|HWY_AVX2|HWY_AVX3|HWY_AVX3_DL),HWY_SSSE3>")
# errno is never read; without it g++ can vectorise loops that take square roots.
target_compile_options(swath_kernels PRIVATE -fno-math-errno)
