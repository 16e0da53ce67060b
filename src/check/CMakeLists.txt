target_sources(quadsplit PRIVATE
  domain_area.cpp
  edge_table.cpp
  float_judge.cpp
  invariants.cpp
  node_grid.cpp
  problem_log.cpp)
# float_judge.cpp replicates numpy's float64 arithmetic: separate rounding of
# every product and sum, never a fused multiply-add (e.g. with -march=native).
set_source_files_properties(float_judge.cpp TARGET_DIRECTORY quadsplit PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
