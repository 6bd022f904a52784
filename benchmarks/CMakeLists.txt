# Benchmarks: detection timing (benchmarks/detect), partition/remesh speed beside CGAL's VSA and the
# Table 1 reproduction (benchmarks/remesh), the peers at equal face count (benchmarks/peers).
add_subdirectory(common)
add_subdirectory(detect)
add_subdirectory(remesh)
add_subdirectory(peers)
