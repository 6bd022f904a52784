// libFuzzer target for the planes file (parsePlanesText): fuzz_planes.
#include "reader_checks.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string failure = symremesh::fuzz::checkPlanesReader(
      std::string_view(reinterpret_cast<const char*>(data), size));
  if (!failure.empty()) {
    std::fprintf(stderr, "planes reader promise broken: %s\n", failure.c_str());
    std::abort();
  }
  return 0;
}
