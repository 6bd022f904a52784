// The `symremesh` executable as a user meets it: exit codes, one-line messages, nothing written on
// failure, existing files never clobbered, and a real end-to-end run with its report.
#include "shapes.h"
#include "symmetry_shapes.h"
#include "test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <utility>

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = symremesh::test::makeTempDir("cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  // `prefix` goes before the command in the shell (e.g. "ulimit -v N && ").
  Outcome run(const std::string& args, const std::string& prefix = "") const {
    const std::string out = path("stdout.txt"), err = path("stderr.txt");
    const std::string cmd = prefix + std::string(SYMREMESH_CLI) + " " + args + " > " + out + " 2> " + err + " < /dev/null";
    const int status = std::system(cmd.c_str());
    Outcome o;
    o.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    o.out = slurp(out);
    o.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return o;
  }
  // A failing command: the given exit code, a message naming `mention`, and no output file.
  void expectFailure(const std::string& args, int code, const std::string& mention,
                     const std::string& output = "") const {
    const Outcome o = run(args);
    EXPECT_EQ(o.code, code) << args << "\n" << o.err;
    EXPECT_NE(o.err.find("symremesh: "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(mention), std::string::npos) << args << "\n" << o.err;
    if (!output.empty()) {
      EXPECT_FALSE(fs::exists(output)) << output;
    }
  }
  std::string dir_;
};

}  // namespace

TEST_F(Cli, HelpVersionAndUsageErrors) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_EQ(run("run --help").code, 0);
  const Outcome v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("symremesh"), std::string::npos);
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(run("remesh " + path("m.obj") + " -o " + path("o.ply") + " --bogus").code, 2);
  EXPECT_EQ(run("remesh " + path("m.obj") + " -o " + path("o.ply") + " --proxies 0").code, 2);
  EXPECT_EQ(run("remesh " + path("m.obj") + " -o " + path("o.ply") + " --proxies many").code, 2);
  EXPECT_EQ(run("remesh " + path("m.obj") + " -o " + path("o.ply") + " --alpha 2").code, 2);
  EXPECT_EQ(run("remesh " + path("m.obj") + " -o " + path("o.ply") + " --chord-error 0").code, 2);
  EXPECT_EQ(run("remesh " + path("m.obj") + " -o " + path("o.ply") + " --max-deviation -1").code, 2);
  EXPECT_EQ(run("remesh " + path("m.obj") + " -o " + path("o.ply") + " --fit-iterations -1").code, 2);
  EXPECT_EQ(run("remesh " + path("m.obj") + " -o " + path("o.ply") + " --symmetrize -1").code, 2);
  EXPECT_EQ(run("detect " + path("m.obj") + " -o " + path("p.json") + " --grid 4").code, 2);
  EXPECT_EQ(run("run " + path("m.obj") + " -o " + path("o.ply") + " --plane 1,0,0").code, 2);
  EXPECT_EQ(run("run " + path("m.obj") + " -o " + path("o.stl")).code, 2);
  EXPECT_FALSE(fs::exists(path("o.ply")));
  fs::create_directories(path("folder"));
  expectFailure("remesh " + path("m.obj") + " -o " + path("folder"), 2, "is a directory");
  expectFailure("remesh " + path("m.obj") + " -o " + path("noext"), 2, "no extension");
  EXPECT_FALSE(fs::exists(path("noext")));
}

TEST_F(Cli, BadInputsExitWith3AndWriteNothing) {
  const std::string out = path("out.ply");
  expectFailure("remesh " + path("missing.obj") + " -o " + out, 3, "missing.obj", out);
  fs::create_directories(path("dir.obj"));
  expectFailure("remesh " + path("dir.obj") + " -o " + out, 3, "directory", out);
  write("empty.off", "");
  expectFailure("remesh " + path("empty.off") + " -o " + out, 3, "empty", out);
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage.push_back(static_cast<char>((i * 131 + 7) % 256));
  write("garbage.ply", garbage);
  expectFailure("remesh " + path("garbage.ply") + " -o " + out, 3, "garbage.ply", out);
  write("nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  expectFailure("remesh " + path("nan.obj") + " -o " + out, 3, "NaN", out);
  write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  expectFailure("remesh " + path("range.obj") + " -o " + out, 3, "out of range", out);
  write("cloud.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  expectFailure("remesh " + path("cloud.off") + " -o " + out, 3, "no faces", out);
  write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  expectFailure("remesh " + path("flat.obj") + " -o " + out, 3, "degenerate", out);
  write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  write("bad.json", "{\"planes\": [{\"normal\": [0, 0, 0], \"offset\": 1}]}");
  expectFailure("remesh " + path("tri.obj") + " -o " + out + " --planes " + path("bad.json"), 3,
                "bad.json", out);
}

TEST_F(Cli, OutputProblemsExitWith4BeforeAnyWork) {
  write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expectFailure("remesh " + path("tri.obj") + " -o " + path("nofolder/out.ply"), 4, "does not exist");
  write("existing.ply", "keep me");
  expectFailure("remesh " + path("tri.obj") + " -o " + path("existing.ply"), 4, "exists");
  EXPECT_EQ(slurp(path("existing.ply")), "keep me");
  expectFailure("remesh " + path("tri.obj") + " -o " + path("tri.obj") + " --force", 4, "input");
  EXPECT_EQ(slurp(path("tri.obj")), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

TEST_F(Cli, GenerateRunAndEvaluateEndToEnd) {
  ASSERT_EQ(run("generate mask --faces 6000 -o " + path("mask.ply")).code, 0);
  const std::string args = "run " + path("mask.ply") + " -o " + path("result.obj") +
                           " --proxies 20 --iterations 10 --grid 32 --planes-out " + path("planes.json") +
                           " --report " + path("report.json") + " --proxy-map " + path("proxies.ply");
  const Outcome o = run(args);
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("repair:"), std::string::npos) << o.err;  // the one repair line
  for (const char* f : {"result.obj", "planes.json", "report.json", "proxies.ply"}) EXPECT_TRUE(fs::exists(path(f))) << f;
  const auto report = nlohmann::json::parse(slurp(path("report.json")));
  for (const char* key : {"repair", "planes", "remesh", "meshing", "evaluate", "timings", "output"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_EQ(report["remesh"]["proxies"].get<int>(), 20);
  // The symmetry error within the proxies that pair, one entry per plane; most of the mask pairs
  // across its left-right plane.
  const std::size_t numPlanes = report["planes"].size();
  ASSERT_GE(numPlanes, 1u);
  for (const char* key :
       {"symmetry_error_paired", "symmetry_error_paired_max", "paired_face_fraction", "paired_fraction",
        "supported_paired_fraction", "supported_vertex_fraction"})
    EXPECT_EQ(report["evaluate"][key].size(), numPlanes) << key;
  EXPECT_GT(report["evaluate"]["paired_face_fraction"][0].get<double>(), 0.5);
  EXPECT_LE(report["evaluate"]["paired_face_fraction"][0].get<double>(), 1.0);
  const auto planes = nlohmann::json::parse(slurp(path("planes.json")));
  ASSERT_GE(planes["planes"].size(), 1u);
  // The mask's left-right plane is x = 0.
  EXPECT_GT(std::abs(planes["planes"][0]["normal"][0].get<double>()), 0.99);
  // Same outputs again without --force: refused, nothing changed.
  const std::string before = slurp(path("result.obj"));
  EXPECT_EQ(run(args).code, 4);
  EXPECT_EQ(slurp(path("result.obj")), before);
  // --quiet: no progress or info lines.
  const Outcome q = run("--quiet " + args + " --force");
  EXPECT_EQ(q.code, 0) << q.err;
  EXPECT_EQ(q.err, "");
  // evaluate prints JSON; a mesh against itself is 0.
  const Outcome e = run("evaluate " + path("mask.ply") + " " + path("mask.ply") + " --plane 1,0,0,0 --samples 2000");
  ASSERT_EQ(e.code, 0) << e.err;
  const auto j = nlohmann::json::parse(e.out);
  EXPECT_LT(j["rmsd"].get<double>(), 1e-12);
  EXPECT_EQ(j["symmetry_error"].size(), 1u);
  // ... with the share of vertices that have an exact mirror partner (the mask is only nearly
  // symmetric), overall and in the supported region.
  ASSERT_EQ(j["paired_fraction"].size(), 1u);
  EXPECT_GE(j["paired_fraction"][0].get<double>(), 0.0);
  EXPECT_LE(j["paired_fraction"][0].get<double>(), 1.0);
  EXPECT_GT(j["supported_vertex_fraction"][0].get<double>(), 0.5);
  EXPECT_LE(j["supported_paired_fraction"][0].get<double>(), 1.0);
  // --chord-error reaches the meshing and the report: a finer threshold gives more points.
  auto secondaryPoints = [&](const std::string& chordError) {
    const std::string report = path("chords-" + chordError + ".json");
    const Outcome c = run("--quiet remesh " + path("mask.ply") + " -o " + path("chords-" + chordError + ".obj") +
                          " --proxies 20 --iterations 10 --plane 1,0,0,0 --chord-error " + chordError +
                          " --report " + report);
    EXPECT_EQ(c.code, 0) << c.err;
    const auto r = nlohmann::json::parse(slurp(report));
    EXPECT_DOUBLE_EQ(r["meshing"]["chord_error"].get<double>(), std::stod(chordError));
    return r["meshing"]["secondary_points"].get<int>();
  };
  EXPECT_GT(secondaryPoints("0.002"), secondaryPoints("0.2"));
  // --fit-iterations reaches the meshing and the report: the fit lowers the RMSD, 0 turns it off.
  auto fitted = [&](const std::string& steps) {
    const std::string report = path("fit-" + steps + ".json");
    const Outcome c = run("--quiet run " + path("mask.ply") + " -o " + path("fit-" + steps + ".obj") +
                          " --proxies 20 --iterations 10 --fit-iterations " + steps + " --report " + report);
    EXPECT_EQ(c.code, 0) << c.err;
    return nlohmann::json::parse(slurp(report));
  };
  const auto off = fitted("0"), on = fitted("3");
  EXPECT_EQ(off["meshing"]["fit"]["steps"].get<int>(), 0);
  EXPECT_GT(on["meshing"]["fit"]["steps"].get<int>(), 0);
  EXPECT_LT(on["meshing"]["fit"]["objective_after"].get<double>(), on["meshing"]["fit"]["objective_before"].get<double>());
  EXPECT_LT(on["evaluate"]["rmsd"].get<double>(), off["evaluate"]["rmsd"].get<double>());
  // --support-distance reaches the partition: with the plane moved off the mask's by 1 % of its
  // diagonal (mirror images 2 % off), a wider support pairs more proxies.
  const double diagonal = j["diagonal"].get<double>();
  auto supported = [&](const std::string& extra) {
    const std::string report = path("support" + std::to_string(extra.size()) + ".json");
    const Outcome s = run("--quiet remesh " + path("mask.ply") + " -o " + path("support.obj") +
                          " --force --proxies 20 --iterations 10 --symmetry 0 --plane 1,0,0," +
                          std::to_string(0.01 * diagonal) + " " + extra + " --report " + report);
    EXPECT_EQ(s.code, 0) << s.err;
    return nlohmann::json::parse(slurp(report))["remesh"];
  };
  const auto narrow = supported(""), wide = supported("--support-distance 0.05");
  EXPECT_EQ(narrow["support_distance"].get<double>(), 0.01);
  EXPECT_TRUE(narrow["support_from_planes"].get<bool>());
  EXPECT_EQ(wide["support_distance"].get<double>(), 0.05);
  EXPECT_FALSE(wide["support_from_planes"].get<bool>());
  EXPECT_GT(wide["symmetric_proxies"].get<int>(), narrow["symmetric_proxies"].get<int>());
  EXPECT_EQ(run("remesh " + path("mask.ply") + " -o " + path("o.ply") + " --support-distance 0").code,
            2);
  // --symmetry reaches the remesh and the report: with the plane 1 % of the diagonal off the
  // mask's (mirror images 2 % apart), moving the input to its midway surface makes the output
  // more symmetric about that plane; 0 moves nothing; off uses no plane.
  auto symmetric = [&](const std::string& value) {
    const std::string report = path("symmetry-" + value + ".json");
    const Outcome s =
        run("--quiet remesh " + path("mask.ply") + " -o " + path("symmetry.obj") +
            " --force --proxies 20 --iterations 10 --plane 1,0,0," +
            std::to_string(0.01 * diagonal) + " --symmetry " + value + " --evaluate --report " + report);
    EXPECT_EQ(s.code, 0) << s.err;
    return nlohmann::json::parse(slurp(report));
  };
  const auto still = symmetric("0"), midway = symmetric("1"), none = symmetric("off");
  EXPECT_EQ(still["remesh"]["symmetry"]["amount"].get<double>(), 0.0);
  EXPECT_EQ(still["remesh"]["symmetry"]["moved_vertices"].get<int>(), 0);
  EXPECT_TRUE(still["remesh"]["symmetry"]["planes_used"].get<bool>());
  EXPECT_EQ(midway["remesh"]["symmetry"]["amount"].get<double>(), 1.0);
  EXPECT_GT(midway["remesh"]["symmetry"]["moved_vertices"].get<int>(), 0);
  EXPECT_GT(midway["remesh"]["symmetry"]["rms_move"].get<double>(), 0.002);
  EXPECT_TRUE(midway["remesh"]["timings"].contains("midway surface"));
  EXPECT_TRUE(still["remesh"]["support_from_planes"].get<bool>());
  EXPECT_FALSE(midway["remesh"]["support_from_planes"].get<bool>());  // computed on the moved surface
  EXPECT_LT(midway["evaluate"]["symmetry_error"][0].get<double>(),
            0.5 * still["evaluate"]["symmetry_error"][0].get<double>());
  EXPECT_FALSE(none["remesh"]["symmetry"]["planes_used"].get<bool>());
  EXPECT_EQ(none["remesh"]["symmetric_proxies"].get<int>(), 0);
  // auto says what it chose, and why.
  const auto chosen = symmetric("auto");
  EXPECT_NE(chosen["remesh"]["symmetry"]["reason"].get<std::string>().find("auto:"), std::string::npos);
  for (const char* bad : {"1.5", "-0.5", "maybe", "0.5x"})
    EXPECT_EQ(run("remesh " + path("mask.ply") + " -o " + path("o.ply") + " --symmetry " + bad).code, 2) << bad;
}

// ShapeNet soups with many components (hundreds of pieces): `run` at 100 proxies and at a face
// budget gives a simplified valid mesh; at the budget, within 2 % of it where the topology allows.
TEST_F(Cli, ManyComponentSoupsSimplifyValidly) {
  if (std::getenv("SYMREMESH_SANITIZE")) GTEST_SKIP() << "slow under the sanitizers";
  const std::pair<const char*, const char*> cases[] = {
      {"c327cc501312d1bab9492d4f3d8bee7c.obj", "--proxies 100"},
      {"442283366e5b20c7a136444fdcc3f2b1.obj", "--faces 2000"},   // 148 components
      {"1a8c91b4803b3470f9c75ffd2648d7cd.obj", "--faces 2000"}};  // 251 components
  for (const auto& [name, target] : cases) {
    SYMREMESH_REQUIRE_SHARED_MESH(soup, std::string("shapenet/") + name);
    SCOPED_TRACE(testing::Message() << name << " " << target);
    const Outcome o = run("--quiet run " + soup + " -o " + path("soup.ply") + " " + target +
                          " --force --report " + path("soup.json"));
    ASSERT_EQ(o.code, 0) << o.err;
    const auto report = nlohmann::json::parse(slurp(path("soup.json")));
    EXPECT_TRUE(report["evaluate"]["result"]["manifold"].get<bool>());
    EXPECT_TRUE(report["evaluate"]["result"]["oriented"].get<bool>());
    const int faces = report["evaluate"]["result"]["faces"].get<int>();
    EXPECT_LT(faces, report["evaluate"]["original"]["faces"].get<int>());
    if (std::string(target) == "--faces 2000") {
      EXPECT_TRUE(report["target"]["reached"].get<bool>());
      EXPECT_LE(faces, 2000);
      EXPECT_GE(faces, 1960);
    }
  }
}

// Every shared mesh of up to 13K faces at 200 and 2,000 faces: the budget met within 2 % (never
// above it), a 2-manifold, oriented output with no self-intersection the input does not have
// (the larger meshes: benchmarks/peers).
TEST_F(Cli, SharedMeshesLandOnTheirBudgetsValidly) {
  if (std::getenv("SYMREMESH_SANITIZE")) GTEST_SKIP() << "slow under the sanitizers";
  for (const char* name : {"max-planck-decimated.obj", "spot.obj", "cow.obj", "fandisk.obj", "cheburashka.obj",
                           "homer.obj", "suzanne.obj", "teapot.obj"}) {
    SYMREMESH_REQUIRE_SHARED_MESH(mesh, name);
    for (int budget : {200, 2000}) {
      SCOPED_TRACE(testing::Message() << name << " at " << budget);
      const Outcome o = run("--quiet run " + mesh + " -o " + path("m.ply") + " --faces " + std::to_string(budget) +
                            " --force --report " + path("m.json"));
      ASSERT_EQ(o.code, 0) << o.err;
      const auto report = nlohmann::json::parse(slurp(path("m.json")));
      const auto& result = report["evaluate"]["result"];
      const long inputFaces = report["evaluate"]["original"]["faces"].get<long>();
      const long faces = result["faces"].get<long>();
      EXPECT_TRUE(result["manifold"].get<bool>() && result["oriented"].get<bool>()) << result.dump();
      if (!report["evaluate"]["original"]["self_intersecting"].get<bool>())
        EXPECT_FALSE(result["self_intersecting"].get<bool>());
      if (inputFaces > budget) {
        EXPECT_LE(faces, budget);
        EXPECT_GE(faces, budget - budget / 50);
      } else {
        EXPECT_LE(faces, inputFaces);
      }
    }
  }
}

// Meshes that are mirror images of themselves within 1e-4 (mirrored before the partition) come
// out exact mirror images with every plane `run` detects, not only their top one: a weaker
// plane's snap must not move a vertex off its mirror image, and the mirrored mesh must not be cut
// at a plane oblique to the mirror plane.
TEST_F(Cli, MirroredMeshesStayExactMirrorImagesWithEveryDetectedPlane) {
  if (std::getenv("SYMREMESH_SANITIZE")) GTEST_SKIP() << "slow under the sanitizers";
  const std::pair<const char*, int> cases[] = {
      {"suzanne.obj", 30},
      {"teapot.obj", 30},
      {"shapenet/4bd1e17e8bfe8d5622309d9bc2301ff1.obj", 100}};
  for (const auto& [name, proxies] : cases) {
    SYMREMESH_REQUIRE_SHARED_MESH(mesh, name);
    SCOPED_TRACE(name);
    const Outcome o = run("--quiet run " + mesh + " -o " + path("m.ply") + " --proxies " +
                          std::to_string(proxies) + " --force --report " + path("m.json"));
    ASSERT_EQ(o.code, 0) << o.err;
    const auto report = nlohmann::json::parse(slurp(path("m.json")));
    EXPECT_GE(report["planes"].size(), 2u);
    EXPECT_GE(report["remesh"]["mirror"]["plane"].get<int>(), 0);
    const int plane = report["remesh"]["mirror"]["plane"].get<int>();
    EXPECT_LE(report["evaluate"]["symmetry_error"][plane].get<double>(), 1e-12);
  }
}

// A scan whose halves differ by more than the approximation error (the decimated Max Planck:
// input symmetry error ~1e-2 of the diagonal): by default (--symmetry auto) the output at 500
// faces is an exact mirror image, every vertex paired, at the price of half the input's asymmetry
// (RMSD within 1.05 x sqrt(plain^2 + (s_in / 2)^2)); off leaves it as asymmetric as the input.
TEST_F(Cli, ByDefaultANearSymmetricScanComesOutAnExactMirrorImage) {
  if (std::getenv("SYMREMESH_SANITIZE")) GTEST_SKIP() << "slow under the sanitizers";
  SYMREMESH_REQUIRE_SHARED_MESH(mesh, "max-planck-decimated.obj");
  auto remeshed = [&](const std::string& symmetry) {
    const std::string report = path("scan-" + symmetry + ".json");
    const Outcome o = run("--quiet run " + mesh + " -o " + path("m.ply") + " --faces 500 --force --symmetry " +
                          symmetry + " --report " + report);
    EXPECT_EQ(o.code, 0) << o.err;
    return nlohmann::json::parse(slurp(report));
  };
  const auto off = remeshed("off"), on = remeshed("auto");
  const double input = on["evaluate"]["symmetry_error_original"][0].get<double>();
  EXPECT_EQ(on["remesh"]["symmetry"]["amount"].get<double>(), 1.0);
  EXPECT_EQ(on["remesh"]["mirror"]["plane"].get<int>(), 0);
  EXPECT_LE(on["evaluate"]["symmetry_error"][0].get<double>(), 1e-12);
  EXPECT_EQ(on["evaluate"]["paired_fraction"][0].get<double>(), 1.0);
  EXPECT_FALSE(off["remesh"]["symmetry"]["planes_used"].get<bool>());
  const double plain = off["evaluate"]["rmsd"].get<double>();
  EXPECT_LE(on["evaluate"]["rmsd"].get<double>(), 1.05 * std::sqrt(plain * plain + input * input / 4.0));
  for (const auto& r : {on, off}) {
    EXPECT_LE(r["evaluate"]["result"]["faces"].get<int>(), 500);
    EXPECT_GE(r["evaluate"]["result"]["faces"].get<int>(), 490);
  }
}

TEST_F(Cli, BatchProcessesAFolderAndSkipsFailures) {
  fs::create_directories(path("in"));
  fs::create_directories(path("out"));
  ASSERT_EQ(run("generate mask --faces 3000 -o " + path("in/a.ply")).code, 0);
  ASSERT_EQ(run("generate mask --faces 2000 --seed 3 -o " + path("in/b.obj")).code, 0);
  write("in/broken.off", "OFF\n3 1 0\n0 0 0\n");
  // Without {name} several inputs cannot share one output.
  EXPECT_EQ(run("run " + path("in") + " -o " + path("out/x.ply") + " --plane 1,0,0,0").code, 2);
  const Outcome o = run("run " + path("in") + " -o " + path("out/{name}-low.ply") +
                        " --proxies 12 --iterations 5 --plane 1,0,0,0");
  EXPECT_EQ(o.code, 1) << o.err;  // one file failed
  EXPECT_TRUE(fs::exists(path("out/a-low.ply")));
  EXPECT_TRUE(fs::exists(path("out/b-low.ply")));
  EXPECT_FALSE(fs::exists(path("out/broken-low.ply")));
  EXPECT_TRUE(fs::exists(path("out/a.report.json")));
  const auto summary = nlohmann::json::parse(slurp(path("out/summary.json")));
  EXPECT_EQ(summary["succeeded"].get<int>(), 2);
  EXPECT_EQ(summary["failed"].get<int>(), 1);
  EXPECT_NE(o.err.find("broken.off"), std::string::npos);
}

TEST_F(Cli, FaceAndErrorTargets) {
  ASSERT_EQ(run("generate mask --faces 4000 -o " + path("m.ply")).code, 0);
  const Outcome f = run("run " + path("m.ply") + " -o " + path("f.ply") + " --faces 300 --iterations 5" +
                        " --plane 1,0,0,0 --report " + path("f.json"));
  ASSERT_EQ(f.code, 0) << f.err;
  const auto rf = nlohmann::json::parse(slurp(path("f.json")));
  EXPECT_EQ(rf["target"]["kind"], "faces");
  EXPECT_TRUE(rf["target"]["reached"].get<bool>());
  EXPECT_LE(rf["output"]["faces"].get<long>(), 300);
  EXPECT_GE(rf["output"]["faces"].get<long>(), 294);
  const Outcome e = run("run " + path("m.ply") + " -o " + path("e.ply") + " --error 0.01 --iterations 5" +
                        " --plane 1,0,0,0 --report " + path("e.json"));
  ASSERT_EQ(e.code, 0) << e.err;
  const auto re = nlohmann::json::parse(slurp(path("e.json")));
  EXPECT_EQ(re["target"]["kind"], "error");
  EXPECT_TRUE(re["target"]["reached"].get<bool>());
  EXPECT_LE(re["target"]["rmsd"].get<double>(), 0.01);
  EXPECT_LE(re["target"]["steps"].size(), 2u);
  EXPECT_EQ(re["target"]["faces"].get<long>(), re["output"]["faces"].get<long>());
  EXPECT_EQ(run("run " + path("m.ply") + " -o " + path("g.ply") + " --faces 300 --proxies 20").code, 2);
}

// An output that is not smaller than its input (too many proxies for the mesh) is flagged, on
// stderr and in the report; a real simplification is not.
TEST_F(Cli, AnOutputNoSmallerThanItsInputIsFlagged) {
  {
    std::ofstream octahedron(path("octahedron.obj"));
    octahedron << "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
                  "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
  }
  auto flagged = [](const nlohmann::json& report) {
    for (const auto& w : report["remesh"]["warnings"])
      if (w.get<std::string>().find("no fewer than the input's") != std::string::npos) return true;
    return false;
  };
  const Outcome o = run("run " + path("octahedron.obj") + " -o " + path("octahedron.ply") +
                        " --proxies 4 --report " + path("octahedron.json"));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("no fewer than the input's 8"), std::string::npos) << o.err;
  const auto report = nlohmann::json::parse(slurp(path("octahedron.json")));
  EXPECT_GE(report["output"]["faces"].get<long>(), 8);
  EXPECT_TRUE(flagged(report));
  ASSERT_EQ(run("generate mask --faces 4000 -o " + path("m.ply")).code, 0);
  ASSERT_EQ(run("--quiet run " + path("m.ply") + " -o " + path("m.obj") +
                " --proxies 20 --iterations 5 --report " + path("m.json")).code,
            0);
  EXPECT_FALSE(flagged(nlohmann::json::parse(slurp(path("m.json")))));
}

TEST_F(Cli, RenderAndHeatmapWritePicturesWeCanReadBack) {
  ASSERT_EQ(run("generate mask --faces 3000 -o " + path("m.ply")).code, 0);
  const Outcome r = run("run " + path("m.ply") + " -o " + path("r.ply") + " --proxies 10 --iterations 3" +
                        " --plane 1,0,0,0 --proxy-map " + path("pm.ply"));
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(run("render " + path("pm.ply") + " " + path("r.ply") + " -o " + path("a.png") +
                " --color none --width 64 --height 48 --wireframe").code, 0);
  const std::string png = slurp(path("a.png"));
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR: width and height, big endian, at bytes 16..23: two panels side by side.
  auto be32 = [&png](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 128u);
  EXPECT_EQ(be32(20), 48u);
  EXPECT_EQ(run("render " + path("pm.ply") + " -o " + path("b.png") + " --color proxies --width 32 --height 32").code, 0);
  EXPECT_EQ(run("render " + path("m.ply") + " -o " + path("c.png") + " --color proxies").code, 3);  // no proxy ids
  EXPECT_EQ(run("render " + path("m.ply") + " -o " + path("d.png") + " --color symmetry").code, 2);  // no plane
  EXPECT_EQ(run("render " + path("m.ply") + " -o " + path("d.jpg")).code, 2);
  ASSERT_EQ(run("evaluate " + path("m.ply") + " " + path("r.ply") + " --plane 1,0,0,0 --samples 1000 --heatmap " +
                path("heat.ply")).code, 0);
  EXPECT_NE(slurp(path("heat.ply")).find("property float deviation"), std::string::npos);
}

// --mirror-tolerance reaches the partition and the report: a box whose two sides are triangulated
// apart has one side mirrored onto the other by default, and kept as it is with 0.
TEST_F(Cli, MirrorToleranceReachesThePartitionAndTheReport) {
  const symremesh::IndexedMesh box = symremesh::test::boxWithSidesTriangulatedApart(6);
  std::ostringstream obj;
  obj.precision(17);
  for (const auto& p : box.positions) obj << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& t : box.triangles)
    obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  write("box.obj", obj.str());
  auto mirror = [&](const std::string& extra) {
    const Outcome o =
        run("--quiet remesh " + path("box.obj") + " -o " + path("box-out.obj") +
            " --force --proxies 12 --plane 1,0,0,0 --symmetry 0 --report " + path("box.json") + extra);
    EXPECT_EQ(o.code, 0) << o.err;
    return nlohmann::json::parse(slurp(path("box.json")))["remesh"]["mirror"];
  };
  const auto on = mirror(""), off = mirror(" --mirror-tolerance 0");
  EXPECT_EQ(on["tolerance"].get<double>(), 1e-3);
  EXPECT_EQ(on["plane"].get<int>(), 0);
  EXPECT_EQ(on["components"][0].get<int>(), 1);
  EXPECT_EQ(on["total_components"].get<int>(), 1);
  EXPECT_NEAR(on["area"][0].get<double>(), 1.0, 1e-9);
  EXPECT_LT(on["twinned"][0].get<double>(), 0.01);
  EXPECT_EQ(on["rejected"].get<std::string>(), "");
  EXPECT_EQ(off["plane"].get<int>(), -1);
  EXPECT_EQ(
      run("remesh " + path("box.obj") + " -o " + path("o.ply") + " --mirror-tolerance 0.5").code,
      2);
  EXPECT_EQ(
      run("remesh " + path("box.obj") + " -o " + path("o.ply") + " --mirror-tolerance -1").code, 2);
}

// The output depends on the input's geometry, not on the order its file lists it in: the mask with
// its vertices renumbered, its faces shuffled and their vertex lists rotated remeshes to the same
// bytes (the repair sorts the faces canonically; every later stage is deterministic).
TEST_F(Cli, TheOrderOfTheInputFileDoesNotChangeTheOutput) {
  ASSERT_EQ(run("generate mask --faces 4000 -o " + path("m.obj")).code, 0);
  symremesh::IndexedMesh mesh;
  std::map<std::array<double, 3>, std::string> colour;  // the mask's paint, `r g b` by position
  std::istringstream in(slurp(path("m.obj")));
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line.substr(std::min<std::size_t>(2, line.size())));
    if (line.rfind("v ", 0) == 0) {
      double x = 0, y = 0, z = 0;
      fields >> x >> y >> z;
      mesh.positions.emplace_back(x, y, z);
      std::getline(fields, colour[{x, y, z}]);
    } else if (line.rfind("f ", 0) == 0) {
      std::array<int, 3> t{};
      fields >> t[0] >> t[1] >> t[2];
      mesh.triangles.push_back({t[0] - 1, t[1] - 1, t[2] - 1});
    }
  }
  ASSERT_GT(mesh.numFaces(), 3000u);
  const symremesh::IndexedMesh shuffled = symremesh::test::reordered(mesh, 7);
  std::ostringstream out;
  out.precision(17);  // the same doubles back
  for (const auto& p : shuffled.positions)
    out << "v " << p.x() << " " << p.y() << " " << p.z() << colour.at({p.x(), p.y(), p.z()}) << "\n";
  for (const auto& t : shuffled.triangles)
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  write("s.obj", out.str());
  for (const char* name : {"m", "s"}) {
    const Outcome o = run(std::string("--quiet run ") + path(std::string(name) + ".obj") + " -o " +
                          path(std::string(name) + "_out.obj") + " --proxies 30");
    ASSERT_EQ(o.code, 0) << o.err;
  }
  const std::string a = slurp(path("m_out.obj")), b = slurp(path("s_out.obj"));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b);
  // The paint came through too: `v x y z r g b`.
  const std::string first = a.substr(a.find("\nv ") + 1, a.find('\n', a.find("\nv ") + 1) - a.find("\nv ") - 1);
  EXPECT_EQ(std::count(first.begin(), first.end(), ' '), 6) << first;
}

// Headers that declare billions of elements: refused as invalid input before any allocation.
TEST_F(Cli, HeadersDeclaringBillionsOfElementsExitWith3) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4000000000\n"
      "property list uchar int vertex_indices\nend_header\n";
  ply.resize(250, '\0');
  write("huge.ply", ply);
  expectFailure("run " + path("huge.ply") + " -o " + path("out.ply"), 3,
                "huge.ply: header declares 4000000000 vertices but the file holds at most",
                path("out.ply"));
  write("huge.off", "OFF\n3000000000 1 0\n0 0 0\n1 0\n");
  expectFailure("run " + path("huge.off") + " -o " + path("out.ply"), 3,
                "huge.off: header declares 3000000000 vertices but the file holds at most 2",
                path("out.ply"));
}

namespace {

// A binary PLY of `positions` and of `faces` triangles face(0), face(1), ..., written in chunks.
void writeBinaryPly(const std::string& file, const std::vector<std::array<float, 3>>& positions,
                    std::size_t faces, const std::function<std::array<int, 3>(std::size_t)>& face) {
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << positions.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << faces
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.write(reinterpret_cast<const char*>(positions.data()),
            static_cast<std::streamsize>(positions.size() * sizeof(positions[0])));
  std::string chunk;
  for (std::size_t f = 0; f < faces; ++f) {
    const std::array<int, 3> t = face(f);
    chunk.push_back(3);
    chunk.append(reinterpret_cast<const char*>(t.data()), sizeof(t));
    if (chunk.size() > (1 << 20) || f + 1 == faces) {
      out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      chunk.clear();
    }
  }
}

// The valid but hostile meshes, with `faces` faces (binary PLY files in `dir`).
struct HostileMeshes {
  std::string degenerate;  // every face a sliver on a line
  std::string withTetra;   // the same and a tetrahedron
  std::string fan;         // a cone fanned from its apex: one vertex shared by every face
  std::string huge;        // an octahedron at 1e300
};

HostileMeshes writeHostileMeshes(const fs::path& dir, std::size_t faces) {
  HostileMeshes m{(dir / "degenerate.ply").string(),
                  (dir / "degenerate-and-tetrahedron.ply").string(), (dir / "fan.ply").string(),
                  (dir / "huge.obj").string()};
  std::vector<std::array<float, 3>> line(faces + 2);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = {static_cast<float>(i), 0, 0};
  auto sliver = [](std::size_t f) {
    const int i = static_cast<int>(f);
    return std::array<int, 3>{i, i + 1, i + 2};
  };
  writeBinaryPly(m.degenerate, line, faces, sliver);
  const int t0 = static_cast<int>(line.size());
  const float s = static_cast<float>(faces);  // as large as the line: the weld is relative
  for (const auto& p : {std::array<float, 3>{0, 0, s}, {s, 0, s}, {0, s, s}, {0, 0, 2 * s}})
    line.push_back(p);
  writeBinaryPly(m.withTetra, line, faces + 4, [&](std::size_t f) {
    const std::array<std::array<int, 3>, 4> tetra{{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
    if (f < faces) return sliver(f);
    const auto& t = tetra[f - faces];
    return std::array<int, 3>{t0 + t[0], t0 + t[1], t0 + t[2]};
  });
  std::vector<std::array<float, 3>> cone{{0, 0, 1}};
  const double pi = std::acos(-1.0);
  for (std::size_t i = 0; i < faces; ++i) {
    cone.push_back({static_cast<float>(std::cos(2 * pi * i / faces)),
                    static_cast<float>(std::sin(2 * pi * i / faces)), 0});
  }
  writeBinaryPly(m.fan, cone, faces, [faces](std::size_t f) {
    return std::array<int, 3>{0, 1 + static_cast<int>(f), 1 + static_cast<int>((f + 1) % faces)};
  });
  std::ofstream(m.huge) << "v 1e300 0 0\nv -1e300 0 0\nv 0 1e300 0\nv 0 -1e300 0\nv 0 0 1e300\n"
                           "v 0 0 -1e300\nf 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\n"
                           "f 4 2 6\nf 1 4 6\n";
  return m;
}

// Faces of the hostile meshes: SYMREMESH_HOSTILE_FACES, by default a million.
std::size_t hostileFaces() {
  const char* env = std::getenv("SYMREMESH_HOSTILE_FACES");
  return env ? std::stoul(env) : 1000000;
}

// A fixed limit of address space for a command on a mesh of `faces` faces: 2 GB and 2 KB a face
// (4 GB for a million faces), as the prefix of a shell command.
std::string addressSpaceLimit(std::size_t faces) {
  return "ulimit -v " + std::to_string(2097152 + 2 * faces) + " && ";
}

}  // namespace

// Valid but hostile meshes end with a clear message or a valid result within
// a fixed limit of address space. SYMREMESH_HOSTILE_FACES=10000000 gives the figures of
// docs/fuzzing.md.
TEST_F(Cli, HostileMeshesEndWithAMessageOrAResultWithinBoundedMemory) {
  if (std::getenv("SYMREMESH_SANITIZE")) GTEST_SKIP() << "address space limits and ASan do not mix";
  const std::size_t n = hostileFaces();
  const HostileMeshes m = writeHostileMeshes(dir_, n);
  const std::string limit = addressSpaceLimit(n);
  auto limited = [&](const std::string& args) {
    const auto start = std::chrono::steady_clock::now();
    const Outcome o = run(args, limit);
    std::cerr << "[ hostile  ] " << args.substr(0, args.find(' ', 8)) << ": exit " << o.code
              << " in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
              << " s\n";
    return o;
  };

  Outcome o = limited("run " + m.degenerate + " -o " + path("degenerate-out.ply"));
  EXPECT_EQ(o.code, 3) << o.err;
  EXPECT_NE(o.err.find("degenerate.ply: all faces are degenerate"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(path("degenerate-out.ply")));

  o = limited("run " + m.withTetra + " -o " + path("tetrahedron.obj") + " --report " +
              path("tetrahedron.json"));
  EXPECT_EQ(o.code, 0) << o.err;
  ASSERT_TRUE(fs::exists(path("tetrahedron.json")));
  const auto report = nlohmann::json::parse(slurp(path("tetrahedron.json")));
  EXPECT_EQ(report["repair"]["output_faces"].get<long>(), 4);
  EXPECT_TRUE(report["evaluate"]["result"]["manifold"].get<bool>());

  // Read, repair and detect finish on the fan (the repair's build was quadratic in the valence);
  // run refuses it before the detection, with nothing written.
  o = limited("detect " + m.fan + " -o " + path("fan.json"));
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(fs::exists(path("fan.json")));
  o = limited("--quiet run " + m.fan + " -o " + path("fan-out.ply"));
  EXPECT_EQ(o.code, 3) << o.err;
  EXPECT_NE(o.err.find("fan.ply: more than 1024 faces meet at the point (0, 0, 1)"), std::string::npos)
      << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_FALSE(fs::exists(path("fan-out.ply")));

  o = limited("--quiet run " + m.huge + " -o " + path("huge-out.ply"));
  EXPECT_EQ(o.code, 3) << o.err;
  EXPECT_NE(o.err.find("huge.obj: vertex 0 has a coordinate of 1e+300"), std::string::npos)
      << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
}

// A fan of as many faces as remesh takes at one point runs through to a valid result; one more
// face is refused.
TEST_F(Cli, AFanAtTheLimitRunsThroughAndOneFaceMoreIsRefused) {
  if (std::getenv("SYMREMESH_SANITIZE")) GTEST_SKIP() << "a minute under ASan; the release run has it";
  constexpr std::size_t kMaxFacesAtOnePoint = 1024;  // remesh.h
  const HostileMeshes m = writeHostileMeshes(dir_, kMaxFacesAtOnePoint);
  Outcome o = run("--quiet run " + m.fan + " -o " + path("fan-out.ply") + " --faces 200 --report " +
                  path("fan.json"));
  ASSERT_EQ(o.code, 0) << o.err;
  const auto report = nlohmann::json::parse(slurp(path("fan.json")));
  const auto& result = report["evaluate"]["result"];
  EXPECT_TRUE(result["manifold"].get<bool>() && result["oriented"].get<bool>()) << result.dump();
  EXPECT_FALSE(result["self_intersecting"].get<bool>()) << result.dump();
  EXPECT_LE(report["output"]["faces"].get<long>(), 204);
  fs::create_directories(path("more"));
  const HostileMeshes more = writeHostileMeshes(path("more"), kMaxFacesAtOnePoint + 1);
  o = run("--quiet run " + more.fan + " -o " + path("more-out.ply"));
  EXPECT_EQ(o.code, 3) << o.err;
  EXPECT_FALSE(fs::exists(path("more-out.ply")));
}

// --help lists the common options, --help-all the advanced ones too; a run's log ends with one
// line of what it made, and its progress lines say which stage ended and how long it took.
TEST_F(Cli, HelpInTwoLevelsAndARunEndsWithItsSummary) {
  const Outcome help = run("run --help"), all = run("run --help-all");
  ASSERT_EQ(help.code, 0);
  ASSERT_EQ(all.code, 0);
  EXPECT_NE(help.out.find("--faces"), std::string::npos);
  EXPECT_EQ(help.out.find("--alpha"), std::string::npos);
  EXPECT_NE(help.out.find("--help-all"), std::string::npos);
  EXPECT_NE(all.out.find("--alpha"), std::string::npos);
  EXPECT_NE(all.out.find("Advanced options"), std::string::npos);
  ASSERT_EQ(run("generate mask --faces 4000 -o " + path("m.ply")).code, 0);
  const Outcome o = run("run " + path("m.ply") + " -o " + path("r.ply") + " --faces 300 --iterations 5");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("\nlloyd done "), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("lloyd 0"), std::string::npos) << o.err;
  const std::string last = o.err.substr(o.err.rfind('\n', o.err.size() - 2) + 1);
  EXPECT_NE(last.find("r.ply: "), std::string::npos) << last;
  EXPECT_NE(last.find(" faces, RMSD "), std::string::npos) << last;
  EXPECT_NE(last.find("vertices paired"), std::string::npos) << last;
  // remesh simplifies only; --evaluate adds the measurement to its report and summary.
  auto remeshed = [&](const std::string& extra) {
    const Outcome r = run("remesh " + path("m.ply") + " -o " + path("q.ply") + " --force --faces 300 --iterations 5"
                          " --report " + path("q.json") + extra);
    EXPECT_EQ(r.code, 0) << r.err;
    const std::string line = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
    return std::make_pair(line, nlohmann::json::parse(slurp(path("q.json"))));
  };
  const auto [plainLine, plain] = remeshed("");
  EXPECT_FALSE(plain.contains("evaluate"));
  EXPECT_EQ(plainLine.find("RMSD"), std::string::npos) << plainLine;
  EXPECT_NE(plainLine.find("q.ply: "), std::string::npos) << plainLine;
  const auto [measuredLine, measured] = remeshed(" --evaluate");
  EXPECT_TRUE(measured["evaluate"].contains("rmsd"));
  EXPECT_NE(measuredLine.find(" faces, RMSD "), std::string::npos) << measuredLine;
}

// glTF in and out: the painted demo mask as .gltf, a skipped points primitive shown as a warning,
// colours carried to the output (or dropped with --no-attributes), broken files exit 3.
TEST_F(Cli, GltfInAndOutKeepsColoursAndWarnsAboutSkippedPrimitives) {
  ASSERT_EQ(run("generate mask --faces 3000 -o " + path("mask.gltf")).code, 0);
  nlohmann::json doc = nlohmann::json::parse(slurp(path("mask.gltf")));
  nlohmann::json& prims = doc["meshes"][0]["primitives"];
  ASSERT_TRUE(prims[0]["attributes"].contains("COLOR_0"));
  prims.push_back({{"attributes", {{"POSITION", prims[0]["attributes"]["POSITION"]}}}, {"mode", 0}});
  write("points.gltf", doc.dump());
  const std::string fast = " --faces 300 --grid 64";
  const Outcome o = run("run " + path("points.gltf") + " -o " + path("out.glb") + fast);
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("warning: " + path("points.gltf") + ": glTF mesh 0 primitive 1 skipped: points"),
            std::string::npos) << o.err;
  EXPECT_EQ(slurp(path("out.glb")).substr(0, 4), "glTF");

  EXPECT_EQ(run("run " + path("mask.gltf") + " -o " + path("colour.ply") + fast).code, 0);
  const std::string ply = slurp(path("colour.ply"));
  EXPECT_NE(ply.substr(0, ply.find("end_header")).find("property uchar red"), std::string::npos);
  EXPECT_EQ(run("run " + path("mask.gltf") + " -o " + path("grey.ply") + fast + " --no-attributes").code, 0);
  const std::string grey = slurp(path("grey.ply"));
  EXPECT_EQ(grey.substr(0, grey.find("end_header")).find("red"), std::string::npos);

  // Broken: a truncated GLB, an accessor beyond its view, an external buffer outside the folder.
  const std::string glb = slurp(path("out.glb"));
  write("cut.glb", glb.substr(0, glb.size() - 40));
  expectFailure("run " + path("cut.glb") + " -o " + path("never.ply"), 3, path("cut.glb"), path("never.ply"));
  nlohmann::json bad = nlohmann::json::parse(slurp(path("mask.gltf")));
  bad["accessors"][0]["count"] = bad["accessors"][0]["count"].get<long>() + 1;
  write("bad.gltf", bad.dump());
  expectFailure("run " + path("bad.gltf") + " -o " + path("never.glb"), 3, "holds at most", path("never.glb"));
  bad = nlohmann::json::parse(slurp(path("mask.gltf")));
  bad["buffers"][0]["uri"] = "../../etc/passwd";
  write("escape.gltf", bad.dump());
  expectFailure("run " + path("escape.gltf") + " -o " + path("never.glb"), 3, path("escape.gltf"), path("never.glb"));
}
