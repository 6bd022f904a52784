# symremesh_remesh: the two stages of remeshing, one library. partition/: the faces split at the
# planes, the midway surface, the mirror maps and halves, the metric and the symmetric VSA
# partition. meshing/: from the partition to the mesh (patch mesh, anchors, chords, constrained
# mirror-paired collapses, the vertex fit). remesh.h: both in one call.
set(SYMREMESH_PARTITION_SOURCES
  partition/src/split_faces.cpp
  partition/src/mirror_blend.cpp
  partition/src/mirror_halves.cpp
  partition/src/vsa_metric.cpp
  partition/src/proxy_fit.cpp
  partition/src/mirror_map.cpp
  partition/src/vsa_partition.cpp
)
set(SYMREMESH_MESHING_SOURCES
  meshing/src/patch_mesh.cpp
  meshing/src/anchors.cpp
  meshing/src/chords.cpp
  meshing/src/face_intersections.cpp
  meshing/src/box_tree.cpp
  meshing/src/lindstrom_turk.cpp
  meshing/src/edge_collapse.cpp
  meshing/src/vertex_fit.cpp
  meshing/src/meshing.cpp
)
add_library(symremesh_remesh ${SYMREMESH_PARTITION_SOURCES} ${SYMREMESH_MESHING_SOURCES} src/remesh.cpp)
add_library(symremesh::remesh ALIAS symremesh_remesh)
target_include_directories(symremesh_remesh PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/partition/include
  ${CMAKE_CURRENT_SOURCE_DIR}/meshing/include)
target_link_libraries(symremesh_remesh
  PUBLIC symremesh_core
  PRIVATE TBB::tbb symremesh_flags)
