# A project of someone else's that uses an installed swath.
cmake_minimum_required(VERSION 3.25)
project(swath_consumer LANGUAGES CXX)
find_package(swath CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE swath::kernels swath::io swath::engine)
