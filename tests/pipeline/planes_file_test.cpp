#include "reader_checks.h"
#include "test_paths.h"

#include "symremesh/core/errors.h"
#include "symremesh/pipeline/atomic_file.h"
#include "symremesh/pipeline/planes_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace symremesh;

TEST(PlanesFile, RoundTripAndExtraFields) {
  const std::string dir = test::makeTempDir("planes");
  SymmetryPlane p;
  p.plane = Plane(Vec3(0, 2, 0), 4.0);  // normalised to (0,1,0), 2
  p.score = 0.9;
  p.support = 0.7;
  p.strength = 0.4;
  p.residual = 1e-3;
  nlohmann::json doc = {{"planes", planesToJson({p})}, {"version", 1}};
  doc["planes"][0]["extra"] = "kept";
  writeTextFileAtomically(dir + "/p.json", doc.dump());
  const auto planes = readPlanesFile(dir + "/p.json");
  ASSERT_EQ(planes.size(), 1u);
  EXPECT_NEAR(planes[0].plane.normal().y(), 1.0, 1e-15);
  EXPECT_NEAR(planes[0].plane.offset(), 2.0, 1e-15);
  EXPECT_DOUBLE_EQ(planes[0].score, 0.9);
  EXPECT_DOUBLE_EQ(planes[0].support, 0.7);
  EXPECT_DOUBLE_EQ(planes[0].strength, 0.4);
  EXPECT_DOUBLE_EQ(planes[0].residual, 1e-3);
  std::filesystem::remove_all(dir);
}

// Files written before the strength existed (or by hand) read with the documented defaults.
TEST(PlanesFile, OptionalFieldsDefault) {
  const std::string dir = test::makeTempDir("planesdefaults");
  writeTextFileAtomically(dir + "/p.json", "{\"planes\": [{\"normal\": [1, 0, 0], \"offset\": 0.5}]}");
  const auto planes = readPlanesFile(dir + "/p.json");
  ASSERT_EQ(planes.size(), 1u);
  EXPECT_DOUBLE_EQ(planes[0].score, 1.0);
  EXPECT_DOUBLE_EQ(planes[0].strength, 1.0);
  EXPECT_DOUBLE_EQ(planes[0].support, 1.0);
  EXPECT_DOUBLE_EQ(planes[0].residual, 0.0);
  std::filesystem::remove_all(dir);
}

TEST(PlanesFile, BadFilesAreInputErrors) {
  const std::string dir = test::makeTempDir("badplanes");
  const char* cases[] = {"{not json", "[]", "{\"planes\": 3}", "{\"planes\": [{\"offset\": 1}]}",
                         "{\"planes\": [{\"normal\": [0,0,0], \"offset\": 1}]}",
                         "{\"planes\": [{\"normal\": [1,0], \"offset\": 1}]}",
                         "{\"planes\": [{\"normal\": [1,0,0]}]}"};
  int i = 0;
  for (const char* text : cases) {
    const std::string path = dir + "/p" + std::to_string(i++) + ".json";
    writeTextFileAtomically(path, text);
    EXPECT_THROW(readPlanesFile(path), InputError) << text;
  }
  EXPECT_THROW(readPlanesFile(dir + "/none.json"), InputError);
  // A file that is no JSON at all: one line naming the file and the place, without the parser's
  // tag or an echo of the (possibly binary) input.
  writeTextFileAtomically(dir + "/mesh.json", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
  try {
    readPlanesFile(dir + "/mesh.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find(dir + "/mesh.json: malformed JSON: parse error at line 1, column 1"), 0u)
        << message;
    EXPECT_EQ(message.find("json.exception"), std::string::npos) << message;
    EXPECT_EQ(message.find("last read"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  std::filesystem::remove_all(dir);
}

TEST(PlanesFile, PlaneArgument) {
  const SymmetryPlane p = parsePlaneArgument("1,0,0,0.5");
  EXPECT_DOUBLE_EQ(p.plane.offset(), 0.5);
  EXPECT_THROW(parsePlaneArgument("1,0,0"), UsageError);
  EXPECT_THROW(parsePlaneArgument("0,0,0,1"), UsageError);
  EXPECT_THROW(parsePlaneArgument("1,0,0,1,2"), UsageError);
  EXPECT_THROW(parsePlaneArgument("a,b,c,d"), UsageError);
}

TEST(PlanesFile, ParsesTextInMemoryAsFromAFile) {
  const std::string text = R"({"planes": [{"normal": [0, 0, 3], "offset": 1.5, "score": 0.5}]})";
  const auto planes = parsePlanesText(text, "mem");
  ASSERT_EQ(planes.size(), 1u);
  EXPECT_DOUBLE_EQ(planes[0].plane.normal().z(), 1.0);
  EXPECT_DOUBLE_EQ(planes[0].plane.offset(), 0.5);
  EXPECT_DOUBLE_EQ(planes[0].score, 0.5);
}

// Finite numbers whose norm or quotient is not: an error naming the file and the plane (the
// plane's own check alone would give a message without either).
TEST(PlanesFile, NormalsAndOffsetsThatOverflowAreInputErrors) {
  auto messageOf = [](const std::string& text) {
    try {
      parsePlanesText(text, "mem");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(messageOf(R"({"planes": [{"normal": [1e300, 1e300, 0], "offset": 0}]})"),
            "mem: plane 0: normal is zero or not finite");
  EXPECT_EQ(messageOf(R"({"planes": [{"normal": [1e-11, 0, 0], "offset": 1e300}]})"),
            "mem: plane 0: offset is not finite");
  EXPECT_EQ(messageOf(R"({"planes": []} trailing)").find("mem: malformed JSON: "), 0u);
}

// Every planes file the fuzz target broke a promise on (tests/fuzz/regressions/planes/) keeps it.
TEST(PlanesFile, FuzzRegressionInputsKeepTheReadersPromises) {
  const std::filesystem::path dir = std::filesystem::path(SYMREMESH_FUZZ_REGRESSIONS) / "planes";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no planes regressions";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(fuzz::checkPlanesReader(data), "") << entry.path();
  }
}
