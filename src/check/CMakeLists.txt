target_sources(quadsplit PRIVATE)
