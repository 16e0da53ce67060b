target_sources(quadsplit PRIVATE laplacian_smoothing.cpp)
