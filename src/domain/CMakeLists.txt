target_sources(quadsplit PRIVATE domain.cpp input_graph.cpp face_walks.cpp face_classes.cpp hole_bridges.cpp prepare_domain.cpp quad_estimate.cpp)
