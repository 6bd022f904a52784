# What the benchmarks share: stats helpers (header-only) and the CGAL VSA baseline, compiled once.
add_library(symremesh_bench_common STATIC cgal_vsa.cpp)
target_include_directories(symremesh_bench_common PUBLIC include)
target_link_libraries(symremesh_bench_common PUBLIC symremesh_core PRIVATE symremesh_flags)
