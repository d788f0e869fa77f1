# Sensor models, batch drivers under oneTBB, pipelines, and the swath command. The parts, one
# folder each under include/swath/ and src/: execution, sensors, surface, pipelines, synthetic.
swath_add_layer(engine)
target_link_libraries(swath_engine PUBLIC swath::io swath::kernels TBB::tbb)
# Private headers are named by their part: "sensors/line_scan_projector.h".
target_include_directories(swath_engine PRIVATE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)

file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(swath ${cli_sources})
target_link_libraries(swath PRIVATE swath::engine swath::workloads CLI11::CLI11)
swath_set_warnings(swath)
