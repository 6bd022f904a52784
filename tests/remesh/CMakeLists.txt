# remesh tests. Partition tests (vsa partition, split faces, metrics, mirror maps):
# remesh_partition_tests. Meshing tests (anchors, triangulation, validity): remesh_meshing_tests.

# Partition tests (owned by the partition work).
symremesh_add_test(remesh_partition_tests
  SOURCES
    split_faces_test.cpp
    vsa_metric_test.cpp
    proxy_fit_test.cpp
    mirror_map_test.cpp
    mirror_halves_test.cpp
    mirror_blend_test.cpp
    vsa_partition_test.cpp
    vsa_partition_real_test.cpp
  LIBS symremesh_remesh symremesh_pipeline)

# Meshing tests (owned by the meshing work).
symremesh_add_test(remesh_meshing_tests
  SOURCES
    meshing_test_partition.cpp
    anchors_test.cpp
    meshing_test.cpp
    vertex_fit_test.cpp
    face_intersections_test.cpp
    edge_collapse_test.cpp
  LIBS symremesh_remesh symremesh_pipeline)
