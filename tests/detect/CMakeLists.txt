# detect tests (tests/detect/<stage>_test.cpp)
symremesh_add_test(detect_stages_test
  SOURCES surface_sampling_test.cpp grid_function_test.cpp symmetry_transform_test.cpp
          principal_planes_test.cpp plane_refinement_test.cpp plane_support_test.cpp
          principal_frame_test.cpp surface_projection_test.cpp symmetry_error_test.cpp
  LIBS symremesh_detect symremesh_pipeline)
symremesh_add_test(detect_test
  SOURCES detect_test.cpp
  LIBS symremesh_detect symremesh_pipeline)
