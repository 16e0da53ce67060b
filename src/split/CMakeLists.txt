target_sources(quadsplit PRIVATE split_cost.cpp six_node.cpp split_search.cpp triangle_fallback.cpp recursive_split.cpp)
