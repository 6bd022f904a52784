# symremesh_remesh: symmetric VSA partition and symmetric meshing on a CGAL Surface_mesh.
# The partition sources (split faces, metrics, proxy fit, mirror maps, Lloyd/teleport) ...
set(SYMREMESH_PARTITION_SOURCES
  src/split_faces.cpp
  src/mirror_blend.cpp
  src/mirror_halves.cpp
  src/vsa_metric.cpp
  src/proxy_fit.cpp
  src/mirror_map.cpp
  src/vsa_partition.cpp
)
# ... and the meshing sources (anchors, chords, the constrained collapses, the vertex fit, one call).
set(SYMREMESH_MESHING_SOURCES
  src/patch_mesh.cpp
  src/anchors.cpp
  src/chords.cpp
  src/face_intersections.cpp
  src/box_tree.cpp
  src/lindstrom_turk.cpp
  src/edge_collapse.cpp
  src/vertex_fit.cpp
  src/meshing.cpp
  src/remesh.cpp
)
add_library(symremesh_remesh ${SYMREMESH_PARTITION_SOURCES} ${SYMREMESH_MESHING_SOURCES})
add_library(symremesh::remesh ALIAS symremesh_remesh)
target_include_directories(symremesh_remesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symremesh_remesh
  PUBLIC symremesh_core
  PRIVATE TBB::tbb symremesh_flags)
