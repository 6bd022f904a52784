# symremesh_core: mesh and plane types, errors, the parallel helper, the progress callback.
add_library(symremesh_core
  src/types.cpp
  src/plane.cpp
  src/parallel.cpp
  src/surface_mesh.cpp
  src/morton.cpp
)
add_library(symremesh::core ALIAS symremesh_core)
target_include_directories(symremesh_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symremesh_core
  PUBLIC Eigen3::Eigen CGAL::CGAL CGAL::TBB_support
  PRIVATE TBB::tbb symremesh_flags)
