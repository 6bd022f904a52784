# peers (docs/benchmarks.md, "Peers at equal face count"): the C++ peers at equal face count. meshoptimizer is optional
# (benchmarks/peers/install-peers installs it): without it peer_simplify has no `meshopt` method,
# so the normal build and CI need none of the peers.
add_executable(peer_simplify peer_simplify.cpp)
target_link_libraries(peer_simplify PRIVATE symremesh_bench_common symremesh_pipeline CLI11::CLI11
                                            nlohmann_json::nlohmann_json symremesh_flags)
find_package(meshoptimizer CONFIG QUIET)
if(TARGET meshoptimizer::meshoptimizer)
  target_link_libraries(peer_simplify PRIVATE meshoptimizer::meshoptimizer)
  target_compile_definitions(peer_simplify PRIVATE SYMREMESH_HAVE_MESHOPTIMIZER=1)
  message(STATUS "peer_simplify: with meshoptimizer ${meshoptimizer_VERSION}")
else()
  target_compile_definitions(peer_simplify PRIVATE SYMREMESH_HAVE_MESHOPTIMIZER=0)
  message(STATUS "peer_simplify: without meshoptimizer (benchmarks/peers/install-peers installs it)")
endif()
