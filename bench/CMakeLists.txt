# One Google Benchmark program, one file per kernel family, so that every ratio (batch against
# scalar, threads against one, against memcpy bandwidth) is measured in a single run.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(swath_bench ${bench_sources})
target_link_libraries(swath_bench PRIVATE swath::engine swath::workloads benchmark::benchmark)
# The dem2image benchmark times the engine's private line-scan projector alone.
target_include_directories(swath_bench PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_compile_definitions(swath_bench PRIVATE SWATH_SHARED_DIR="${SWATH_SHARED_DIR}")
swath_set_warnings(swath_bench)

# The table of scripts/bench, from swath_bench's JSON.
add_executable(swath_bench_report report/report.cpp)
target_link_libraries(swath_bench_report PRIVATE nlohmann_json::nlohmann_json)
swath_set_warnings(swath_bench_report)
