find_package(benchmark REQUIRED)
add_executable(quadsplit_bench bench_mesh.cpp)
target_link_libraries(quadsplit_bench PRIVATE quadsplit quadsplit_warnings benchmark::benchmark)
target_sources(quadsplit_bench PRIVATE bench_writers.cpp)
# The stage benchmarks call the stages directly.
target_include_directories(quadsplit_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
