#include "test_paths.h"

#include <cstdlib>
#include <filesystem>
#include <random>

namespace fs = std::filesystem;

namespace symremesh::test {

std::string sharedMeshesDir() {
  if (const char* env = std::getenv("SYMREMESH_MESHES")) return fs::is_directory(env) ? env : "";
  const std::string dir = SYMREMESH_SHARED_MESHES;
  return fs::is_directory(dir) ? dir : "";
}

std::string sharedMesh(const std::string& name) {
  const std::string dir = sharedMeshesDir();
  if (dir.empty()) return "";
  const fs::path p = fs::path(dir) / name;
  return fs::exists(p) ? p.string() : "";
}

std::string makeTempDir(const std::string& tag) {
  std::random_device rd;
  const fs::path p = fs::temp_directory_path() /
                     ("symremesh-test-" + tag + "-" + std::to_string(rd()) + std::to_string(rd()));
  fs::create_directories(p);
  return p.string();
}

}  // namespace symremesh::test
