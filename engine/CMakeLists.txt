# Sensor models, batch drivers under oneTBB, pipelines, and the swath command.
swath_add_layer(engine)
target_link_libraries(swath_engine PUBLIC swath::io swath::kernels TBB::tbb)

file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(swath ${cli_sources})
target_link_libraries(swath PRIVATE swath::engine CLI11::CLI11)
swath_set_warnings(swath)
