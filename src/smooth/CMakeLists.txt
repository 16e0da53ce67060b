target_sources(quadsplit PRIVATE node_rings.cpp smoothing_sweeps.cpp laplacian_smoothing.cpp quality_optimization.cpp
                                 quality_stages.cpp)
