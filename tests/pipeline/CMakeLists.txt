symremesh_add_test(pipeline_tests
  SOURCES mesh_io_test.cpp atomic_file_test.cpp repair_test.cpp evaluate_test.cpp
          planes_file_test.cpp demo_model_test.cpp render_test.cpp triangle_tree_test.cpp
          morton_test.cpp run_test.cpp gltf_io_test.cpp attribute_transfer_test.cpp
  LIBS symremesh_pipeline)

# The executable as users run it.
symremesh_add_test(cli_tests SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE SYMREMESH_CLI="$<TARGET_FILE:symremesh>")
add_dependencies(cli_tests symremesh)
# reader_checks.h and the inputs the fuzz targets found problems with (tests/fuzz/regressions),
# replayed by mesh_io_test and planes_file_test.
target_include_directories(pipeline_tests PRIVATE ${STB_INCLUDE_DIR}
                                                  ${PROJECT_SOURCE_DIR}/tests/fuzz)
target_compile_definitions(pipeline_tests PRIVATE
  SYMREMESH_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
