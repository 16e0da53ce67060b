target_sources(quadsplit PRIVATE quad_topology.cpp topological_cleanup.cpp)
