target_sources(quadsplit PRIVATE irregular_count.cpp quad_topology.cpp topological_cleanup.cpp)
