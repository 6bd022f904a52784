symremesh_add_test(pipeline_tests
  SOURCES mesh_io_test.cpp atomic_file_test.cpp repair_test.cpp evaluate_test.cpp
          planes_file_test.cpp demo_model_test.cpp
  LIBS symremesh_pipeline)
