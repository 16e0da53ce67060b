target_sources(quadsplit PRIVATE predicates.cpp segment_grid.cpp line_spacing.cpp)
