# remesh benchmarks (partition_benchmark: owned by the partition work; table1: lead)

# partition_benchmark (owned by the partition work): our Lloyd iteration beside CGAL's VSA and
# the cost curve over subdivided meshes.
add_executable(partition_benchmark partition_benchmark.cpp)
target_link_libraries(partition_benchmark PRIVATE symremesh_remesh symremesh_pipeline CLI11::CLI11
                                                  TBB::tbb symremesh_flags)
target_compile_definitions(partition_benchmark PRIVATE
  SYMREMESH_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")
