find_package(benchmark REQUIRED)
add_executable(quadsplit_bench bench_mesh.cpp)
target_link_libraries(quadsplit_bench PRIVATE quadsplit quadsplit_warnings benchmark::benchmark)
target_sources(quadsplit_bench PRIVATE bench_writers.cpp)
