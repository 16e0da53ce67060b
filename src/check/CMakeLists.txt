target_sources(quadsplit PRIVATE
  domain_area.cpp
  edge_table.cpp
  invariants.cpp
  node_grid.cpp
  problem_log.cpp)
