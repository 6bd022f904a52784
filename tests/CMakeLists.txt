# Tests mirror the source layout: tests/<module>/<algorithm>_test.cpp. Real meshes are read from
# ../shared/meshes when present (SYMREMESH_SHARED_MESHES); tests that need them skip otherwise.
find_package(GTest REQUIRED)
include(GoogleTest)

get_filename_component(SYMREMESH_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/meshes" ABSOLUTE)

add_library(symremesh_test_support STATIC support/shapes.cpp support/test_paths.cpp
                                             support/symmetry_shapes.cpp)
target_include_directories(symremesh_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(symremesh_test_support PUBLIC symremesh_core GTest::gtest PRIVATE symremesh_flags)
target_compile_definitions(symremesh_test_support PRIVATE
  SYMREMESH_SHARED_MESHES="${SYMREMESH_SHARED_MESHES}")

# symremesh_add_test(NAME sources... LIBS libs...)
function(symremesh_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} symremesh_test_support GTest::gtest_main
                                        symremesh_flags)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

add_subdirectory(pipeline)
add_subdirectory(detect)
add_subdirectory(remesh)

# The Python module's tests where it is built; otherwise one test that says why they do not run.
if(SYMREMESH_PYTHON_BUILT)
  add_subdirectory(python)
elseif(NOT SYMREMESH_SANITIZE)
  add_test(NAME python_module COMMAND sh -c "echo 'skipped: no Python module (SYMREMESH_PYTHON is off, or pybind11 was not found: scripts/bootstrap installs pybind11-dev)'; exit 77")
  set_tests_properties(python_module PROPERTIES SKIP_RETURN_CODE 77)
endif()
