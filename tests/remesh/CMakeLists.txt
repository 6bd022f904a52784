# remesh tests. Partition tests (vsa partition, split faces, metrics, mirror maps):
# remesh_partition_tests. Meshing tests (anchors, triangulation, validity): remesh_meshing_tests.
