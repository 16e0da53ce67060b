target_sources(quadsplit PRIVATE predicates.cpp)
