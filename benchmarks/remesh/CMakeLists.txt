# remesh benchmarks (partition_benchmark: owned by the partition work; table1: lead)

# partition_benchmark (owned by the partition work): our Lloyd iteration beside CGAL's VSA and
# the cost curve over subdivided meshes.
add_executable(partition_benchmark partition_benchmark.cpp)
target_link_libraries(partition_benchmark PRIVATE symremesh_bench_common symremesh_remesh symremesh_pipeline CLI11::CLI11
                                                  TBB::tbb symremesh_flags)
target_compile_definitions(partition_benchmark PRIVATE
  SYMREMESH_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")

# table1 (lead): the paper's Table 1 (proxy-growing time per model) reproduced on the shared meshes
# beside CGAL 5.5 VSA, with accuracy, symmetry error and validity; docs/benchmarks.md.
add_executable(table1 table1.cpp)
target_link_libraries(table1 PRIVATE symremesh_bench_common symremesh_remesh symremesh_detect symremesh_pipeline CLI11::CLI11
                                     symremesh_flags)
target_compile_definitions(table1 PRIVATE
  SYMREMESH_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")

# scaling_benchmark (lead): time per Lloyd iteration over subdivided meshes and proxy counts
# against n log n (VsaPartitioner's stepwise API); docs/benchmarks.md.
add_executable(scaling_benchmark scaling_benchmark.cpp)
target_link_libraries(scaling_benchmark PRIVATE symremesh_bench_common symremesh_remesh symremesh_detect symremesh_pipeline
                                                CLI11::CLI11 symremesh_flags)
target_compile_definitions(scaling_benchmark PRIVATE
  SYMREMESH_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")
