target_sources(quadsplit PRIVATE best_of_stages.cpp boundary_fan.cpp flat_vertex_insert.cpp irregular_count.cpp local_polish.cpp pair_moves.cpp quad_topology.cpp topological_cleanup.cpp)
