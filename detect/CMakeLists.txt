# symremesh_detect: symmetry transform, principal planes, ISP refinement, support.
add_library(symremesh_detect
  src/surface_sampling.cpp
  src/grid_function.cpp
  src/symmetry_transform.cpp
  src/principal_planes.cpp
  src/nearest_samples.cpp
  src/plane_refinement.cpp
  src/plane_support.cpp
  src/surface_projection.cpp
  src/symmetry_error.cpp
  src/surface_refinement.cpp
  src/principal_frame.cpp
  src/detect.cpp
)
add_library(symremesh::detect ALIAS symremesh_detect)
target_include_directories(symremesh_detect PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symremesh_detect
  PUBLIC symremesh_core
  PRIVATE TBB::tbb PkgConfig::FFTW3F ${LZ4_LIBRARY} symremesh_flags)
target_include_directories(symremesh_detect PRIVATE ${FLANN_INCLUDE_DIR})
