# symremesh_pipeline: mesh I/O, repair, evaluation, planes file, reports, demo model, and the
# run orchestration; the `symremesh` executable (cli/) only parses options and calls it.
add_library(symremesh_pipeline
  src/atomic_file.cpp
  src/mesh_read.cpp
  src/mesh_write.cpp
  src/gltf_io.cpp
  src/repair.cpp
  src/attribute_transfer.cpp
  src/evaluate.cpp
  src/planes_file.cpp
  src/report.cpp
  src/demo_model.cpp
  src/run.cpp
  src/batch.cpp
  src/render.cpp
  src/pictures.cpp
)
add_library(symremesh::pipeline ALIAS symremesh_pipeline)
target_include_directories(symremesh_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symremesh_pipeline
  PUBLIC symremesh_core symremesh_detect symremesh_remesh nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb symremesh_flags)
target_include_directories(symremesh_pipeline PRIVATE ${STB_INCLUDE_DIR})
target_include_directories(symremesh_pipeline SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})

add_executable(symremesh cli/main.cpp cli/progress_printer.cpp)
target_link_libraries(symremesh PRIVATE symremesh_pipeline CLI11::CLI11 symremesh_flags)
install(TARGETS symremesh RUNTIME DESTINATION bin)
