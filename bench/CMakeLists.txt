find_package(benchmark REQUIRED)
add_executable(quadsplit_bench bench_mesh.cpp)
target_link_libraries(quadsplit_bench PRIVATE quadsplit quadsplit_warnings benchmark::benchmark)
target_sources(quadsplit_bench PRIVATE bench_writers.cpp)
# The stage benchmarks call the stages directly.
target_include_directories(quadsplit_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)

# CPU time of the quality stages on one .poly (docs/quality.md).
add_executable(quadsplit_quality_timing quality_stages_timing.cpp)
target_link_libraries(quadsplit_quality_timing PRIVATE quadsplit quadsplit_warnings)
target_include_directories(quadsplit_quality_timing PRIVATE ${PROJECT_SOURCE_DIR}/src)

# Split-cost tuning harness (docs/quality.md).
add_executable(quadsplit_tune_split_cost tune_split_cost.cpp)
target_link_libraries(quadsplit_tune_split_cost PRIVATE quadsplit quadsplit_warnings)

# CPU and wall time of the splitting stage for 1 and 2 threads (docs/benchmarks.md).
add_executable(quadsplit_split_timing split_timing.cpp)
target_link_libraries(quadsplit_split_timing PRIVATE quadsplit quadsplit_warnings)
target_include_directories(quadsplit_split_timing PRIVATE ${PROJECT_SOURCE_DIR}/src)
