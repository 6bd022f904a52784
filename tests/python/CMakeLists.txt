# The Python module's and the Blender add-on's pytest suites (docs/python.md, docs/blender.md), one
# ctest each, run on the module in the build tree. run_pytest.py exits 77 (skipped) with the reason
# where numpy, pytest, blender or (for the Dask batch) distributed is missing.
set(SYMREMESH_PYTHON_TEST_ENV
  "PYTHONPATH=${PROJECT_BINARY_DIR}/pipeline/python:${CMAKE_CURRENT_SOURCE_DIR}"
  "SYMREMESH_CLI=$<TARGET_FILE:symremesh>"
  "SYMREMESH_BUILD=${PROJECT_BINARY_DIR}"
  "SYMREMESH_SOURCE=${PROJECT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1")
foreach(suite module cli_equal blender batch)
  add_test(NAME python_${suite}
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${suite} PROPERTIES ENVIRONMENT "${SYMREMESH_PYTHON_TEST_ENV}"
                                                  SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()
