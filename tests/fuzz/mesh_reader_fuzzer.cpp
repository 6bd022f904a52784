// libFuzzer target for one mesh reader, chosen at compile time by SYMREMESH_FUZZ_FORMAT (kObj,
// kPly, kOff or kStl): fuzz_obj, fuzz_ply, fuzz_off, fuzz_stl. Any broken promise of
// reader_checks.h aborts, and so does any exception other than InputError (std::bad_alloc
// included), as do the sanitizers' findings.
#include "reader_checks.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string failure =
      symremesh::fuzz::checkMeshReader(std::string_view(reinterpret_cast<const char*>(data), size),
                                       symremesh::MeshFormat::SYMREMESH_FUZZ_FORMAT);
  if (!failure.empty()) {
    std::fprintf(stderr, "reader promise broken: %s\n", failure.c_str());
    std::abort();
  }
  return 0;
}
