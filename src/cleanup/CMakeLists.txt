target_sources(quadsplit PRIVATE best_of_stages.cpp quad_topology.cpp topological_cleanup.cpp)
