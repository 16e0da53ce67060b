target_sources(quadsplit PRIVATE quality.cpp)
target_sources(quadsplit PRIVATE summary.cpp)
target_sources(quadsplit PRIVATE distribution.cpp)
target_sources(quadsplit PRIVATE irregular_vertices.cpp)
