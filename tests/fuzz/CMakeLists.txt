# libFuzzer targets: one per mesh reader (fuzz_obj, fuzz_ply, fuzz_off, fuzz_stl, fuzz_gltf) and one for the
# planes file (fuzz_planes), under AddressSanitizer and UndefinedBehaviorSanitizer; fuzz_seeds
# writes their seed corpus. Built with clang when SYMREMESH_FUZZ is ON (`make fuzz`, which runs
# tests/fuzz/run); only the readers are compiled here, not CGAL's translation units, so the whole
# build takes about a minute. docs/fuzzing.md has the figures.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SYMREMESH_FUZZ needs clang with libFuzzer: configure with "
                      "-DCMAKE_CXX_COMPILER=clang++-14 (make fuzz does)")
endif()

set(SYMREMESH_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all)

# symremesh_add_readers(NAME [EXCLUDE_FROM_ALL]): the readers' sources as a static library.
function(symremesh_add_readers name)
  add_library(${name} STATIC ${ARGN}
    ${PROJECT_SOURCE_DIR}/pipeline/src/mesh_read.cpp
    ${PROJECT_SOURCE_DIR}/pipeline/src/gltf_io.cpp
    ${PROJECT_SOURCE_DIR}/pipeline/src/planes_file.cpp
    ${PROJECT_SOURCE_DIR}/pipeline/core/src/plane.cpp)
  target_include_directories(${name} PUBLIC
    ${PROJECT_SOURCE_DIR}/pipeline/include ${PROJECT_SOURCE_DIR}/pipeline/core/include)
  target_include_directories(${name} SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
  target_link_libraries(${name}
    PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE symremesh_flags)
endfunction()

# The readers, instrumented for coverage feedback (-fsanitize=fuzzer-no-link).
symremesh_add_readers(symremesh_fuzz_readers)
target_compile_options(symremesh_fuzz_readers PUBLIC ${SYMREMESH_FUZZ_SANITIZERS}
                                                      -fno-omit-frame-pointer -g
                                              PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(symremesh_fuzz_readers PUBLIC ${SYMREMESH_FUZZ_SANITIZERS})

# The same sources with clang's source-based coverage instead of the sanitizers, for the line and
# region coverage a corpus reaches (tests/fuzz/run --coverage; not built by default).
symremesh_add_readers(symremesh_fuzz_readers_coverage EXCLUDE_FROM_ALL)
target_compile_options(symremesh_fuzz_readers_coverage PUBLIC -fprofile-instr-generate -fcoverage-mapping)
target_link_options(symremesh_fuzz_readers_coverage PUBLIC -fprofile-instr-generate)

# symremesh_add_fuzzer(NAME SOURCE [FORMAT]): a libFuzzer executable over the readers, and
# NAME_coverage over the coverage build of them.
function(symremesh_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE symremesh_fuzz_readers symremesh_flags)
  add_executable(${name}_coverage EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name}_coverage PRIVATE symremesh_fuzz_readers_coverage symremesh_flags)
  foreach(target ${name} ${name}_coverage)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    if(ARGC GREATER 2)
      target_compile_definitions(${target} PRIVATE SYMREMESH_FUZZ_FORMAT=${ARGV2})
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY SYMREMESH_FUZZERS ${name})
  set_property(GLOBAL APPEND PROPERTY SYMREMESH_FUZZERS_COVERAGE ${name}_coverage)
endfunction()

symremesh_add_fuzzer(fuzz_obj mesh_reader_fuzzer.cpp kObj)
symremesh_add_fuzzer(fuzz_ply mesh_reader_fuzzer.cpp kPly)
symremesh_add_fuzzer(fuzz_off mesh_reader_fuzzer.cpp kOff)
symremesh_add_fuzzer(fuzz_stl mesh_reader_fuzzer.cpp kStl)
symremesh_add_fuzzer(fuzz_gltf mesh_reader_fuzzer.cpp kGltf)
symremesh_add_fuzzer(fuzz_planes planes_file_fuzzer.cpp)

# The seed corpus: the readers above (so it also runs under the sanitizers) and the writer.
add_executable(fuzz_seeds make_seeds.cpp
  ${PROJECT_SOURCE_DIR}/pipeline/src/mesh_write.cpp ${PROJECT_SOURCE_DIR}/pipeline/src/atomic_file.cpp)
target_link_libraries(fuzz_seeds PRIVATE symremesh_fuzz_readers symremesh_flags)
target_include_directories(fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # base64.h

get_property(fuzzers GLOBAL PROPERTY SYMREMESH_FUZZERS)
add_custom_target(symremesh_fuzzers DEPENDS ${fuzzers} fuzz_seeds)
get_property(coverage GLOBAL PROPERTY SYMREMESH_FUZZERS_COVERAGE)
add_custom_target(symremesh_fuzzers_coverage DEPENDS ${coverage})
