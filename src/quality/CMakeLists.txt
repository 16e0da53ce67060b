target_sources(quadsplit PRIVATE quality.cpp)
target_sources(quadsplit PRIVATE summary.cpp)
