# One folder per pipeline stage; each adds its files to the quadsplit target.
add_subdirectory(geometry)
add_subdirectory(domain)
add_subdirectory(split)
add_subdirectory(smooth)
add_subdirectory(check)
add_subdirectory(quality)
add_subdirectory(io)
target_sources(quadsplit PRIVATE mesh.cpp)
