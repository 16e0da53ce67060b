target_sources(quadsplit PRIVATE work_mesh.cpp line_nodes.cpp)
