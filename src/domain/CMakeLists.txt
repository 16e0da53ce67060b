target_sources(quadsplit PRIVATE domain.cpp)
