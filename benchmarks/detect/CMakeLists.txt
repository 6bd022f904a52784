# detect benchmarks: stage and per-direction timing on a real mesh, a grid sweep with the accuracy
# against planted exact planes, the procedural accuracy targets, rigid-motion invariance on the
# shared real meshes, and a ShapeNet soup run.
add_executable(detect_benchmark detect_benchmark.cpp)
target_link_libraries(detect_benchmark PRIVATE symremesh_bench_common symremesh_detect symremesh_pipeline
                                               symremesh_test_support symremesh_flags)
target_compile_definitions(detect_benchmark PRIVATE
  SYMREMESH_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")
