// Outputs are written atomically: a failed write leaves no file and never changes an existing one.
#include "shapes.h"
#include "test_paths.h"

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/mesh_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace symremesh;

namespace {
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST(AtomicFile, FailedWriteLeavesExistingFileAndNoTemporary) {
  const std::string dir = test::makeTempDir("atomic");
  const std::string target = dir + "/out.txt";
  writeTextFileAtomically(target, "original");
  EXPECT_THROW(writeFileAtomically(target, [](std::ostream& out) {
                 out << "partial";
                 throw ProcessingError("boom");
               }),
               ProcessingError);
  EXPECT_EQ(slurp(target), "original");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_THROW(writeFileAtomically(dir + "/new.txt", [](std::ostream&) { throw ProcessingError("x"); }),
               ProcessingError);
  EXPECT_FALSE(fs::exists(dir + "/new.txt"));
  fs::remove_all(dir);
}

TEST(AtomicFile, OutputPathChecks) {
  const std::string dir = test::makeTempDir("paths");
  EXPECT_THROW(checkOutputPath(dir + "/missing/out.ply", true), OutputError);
  EXPECT_THROW(checkOutputPath(dir, true), OutputError);
  EXPECT_NO_THROW(checkOutputPath(dir + "/new.ply", false));
  writeTextFileAtomically(dir + "/exists.ply", "x");
  EXPECT_THROW(checkOutputPath(dir + "/exists.ply", false), OutputError);
  EXPECT_NO_THROW(checkOutputPath(dir + "/exists.ply", true));
  EXPECT_THROW(writeMeshFile(dir + "/missing/out.ply", test::icosphere(0)), OutputError);
  EXPECT_THROW(writeMeshFile(dir + "/out.stl", test::icosphere(0)), UsageError);
  fs::remove_all(dir);
}
