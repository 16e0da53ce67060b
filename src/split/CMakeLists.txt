target_sources(quadsplit PRIVATE split_cost.cpp six_node.cpp split_search.cpp split_admissibility.cpp triangle_fallback.cpp direct_quadrangulation.cpp recursive_split.cpp mapped_patch.cpp)
