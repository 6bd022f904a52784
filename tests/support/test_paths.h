// Where the shared real meshes are, and a skip helper for tests that need them.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace symremesh::test {

// Folder of ../shared/meshes as seen from the source tree ("" when absent). The environment
// variable SYMREMESH_MESHES overrides it.
std::string sharedMeshesDir();

// Full path of a shared mesh, or "" when it is not available.
std::string sharedMesh(const std::string& name);

// A fresh empty temporary folder for one test.
std::string makeTempDir(const std::string& tag);

}  // namespace symremesh::test

// Skips the current test when the shared mesh is missing.
#define SYMREMESH_REQUIRE_SHARED_MESH(var, name)                                 \
  const std::string var = ::symremesh::test::sharedMesh(name);                   \
  if (var.empty()) GTEST_SKIP() << "shared mesh " << (name) << " not available"
