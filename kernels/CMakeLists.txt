# Pure mathematics: the C++ standard library and Eigen, nothing else (tests/cmake checks it).
swath_add_layer(kernels)
target_link_libraries(swath_kernels PUBLIC Eigen3::Eigen)
