# symremesh: symmetry-aware mesh simplification.
# One library target per top-level folder (detect, remesh, pipeline) plus the small core under
# pipeline/core; one executable, `symremesh`.
cmake_minimum_required(VERSION 3.20)
project(symremesh VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

option(SYMREMESH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SYMREMESH_BUILD_BENCHMARKS "Build the benchmarks (table1, scaling, detect timing)" ON)
option(SYMREMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SYMREMESH_WERROR "Treat warnings as errors" OFF)
option(SYMREMESH_FUZZ "Build the libFuzzer targets of the readers (needs clang; make fuzz)" OFF)
option(SYMREMESH_PYTHON "Build the Python module where pybind11 is found (pipeline/python)" ON)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
include(CGAL_TBB_support)  # CGAL::TBB_support: CGAL_LINKED_WITH_TBB, for PMP's parallel self-intersection test
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
find_path(FLANN_INCLUDE_DIR flann/flann.hpp REQUIRED)
find_library(LZ4_LIBRARY lz4 REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)  # header-only; glTF in pipeline/src/gltf_io.cpp

# The Python module: only where pybind11 is found, and not in the sanitizer or fuzz builds (an
# instrumented extension loads into python only with the sanitizer runtime preloaded).
set(SYMREMESH_PYTHON_BUILT OFF)
if(SYMREMESH_PYTHON AND NOT SYMREMESH_SANITIZE AND NOT SYMREMESH_FUZZ)
  # Blender's Python is Debian's: prefer it to another python3 earlier on the PATH (pyenv).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    set(SYMREMESH_PYTHON_BUILT ON)
    # The static libraries are linked into the extension module.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    message(STATUS "symremesh: Python module with pybind11 ${pybind11_VERSION} for ${Python_EXECUTABLE}")
  else()
    message(STATUS "symremesh: no Python module (pybind11 not found; scripts/bootstrap installs pybind11-dev)")
  endif()
endif()

# Warnings and reproducible floating point (no fused multiply-add contraction: serial and parallel
# runs, and runs on different machines, give the same bits).
add_library(symremesh_flags INTERFACE)
target_compile_options(symremesh_flags INTERFACE -Wall -Wextra -Wno-unused-parameter -ffp-contract=off)
if(SYMREMESH_WERROR)
  target_compile_options(symremesh_flags INTERFACE -Werror)
endif()
if(SYMREMESH_SANITIZE)
  target_compile_options(symremesh_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(symremesh_flags INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(pipeline/core)
add_subdirectory(detect)
add_subdirectory(remesh)
add_subdirectory(pipeline)
if(SYMREMESH_PYTHON_BUILT)
  add_subdirectory(pipeline/python)
endif()

if(SYMREMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SYMREMESH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(SYMREMESH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
