# symremesh_remesh: symmetric VSA partition and symmetric meshing on a CGAL Surface_mesh.
add_library(symremesh_remesh
  src/vsa_partition.cpp
  src/meshing.cpp
  src/remesh.cpp
)
add_library(symremesh::remesh ALIAS symremesh_remesh)
target_include_directories(symremesh_remesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symremesh_remesh
  PUBLIC symremesh_core
  PRIVATE TBB::tbb symremesh_flags)
