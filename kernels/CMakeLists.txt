# Pure mathematics: the C++ standard library and Eigen, nothing else (tests/cmake checks it).
swath_add_layer(kernels)
target_link_libraries(swath_kernels PUBLIC Eigen3::Eigen)
# errno is never read; without it g++ can vectorise loops that take square roots.
target_compile_options(swath_kernels PRIVATE -fno-math-errno)
