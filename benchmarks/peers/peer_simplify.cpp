// The C++ peers of benchmarks/peers/ at a face budget, on the project's own repaired input:
//
//   peer_simplify repair   IN OUT            the repaired 2-manifold input every method is given
//   peer_simplify cgal-lt  IN OUT --faces N  CGAL 5.5 edge collapse, Lindstrom-Turk cost and
//                                            Bounded_normal_change_placement<LindstromTurk_placement>
//   peer_simplify meshopt  IN OUT --faces N  meshoptimizer's meshopt_simplify (when built with it)
//   peer_simplify cgal-vsa IN OUT --faces N  CGAL 5.5 VSA, the proxy count searched for N faces
//   peer_simplify --methods                  the methods this build has, one a line
//
// Prints one JSON line on stdout: method, input and output faces, `seconds` (the simplification
// itself: no reading, repair or writing), and what a reader of the table needs (`note`).
//
// Facts a reader needs:
// - CGAL 5.5's edge_collapse stops on edge counts (Count_stop_predicate); here a visitor counts the
//   faces each collapse removes (two for an interior edge, one for a border edge) and the stop
//   predicate stops at N faces, so the output has N or N - 1 faces unless no edge may collapse.
// - meshopt_simplify is asked for 3N indices with target_error 1.0 (100 % of the extents, i.e. no
//   error bound) and options 0. It keeps a subset of the input's vertices and stops early where its
//   topology rules forbid further collapses; what it gives is written, with a note when above N.
//   Positions are handed to it as floats; the output takes the input's double positions.
// - CGAL's VSA (HIERARCHICAL seeding, 30 Lloyd iterations, extract_mesh with its defaults, as in
//   table1) makes about 2-5 faces per proxy, not monotonically: the proxy count is rescaled by
//   N / faces for up to --runs runs (bracketed), the run nearest N is written, and `seconds` is
//   that run's (the search is the benchmark's, not VSA's).
#include "symremesh/core/errors.h"
#include "symremesh/core/surface_mesh.h"
#include "symremesh/pipeline/mesh_io.h"
#include "symremesh/pipeline/repair.h"

#include "symremesh/bench/cgal_vsa.h"

#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#if SYMREMESH_HAVE_MESHOPTIMIZER
#include <meshoptimizer.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

using namespace symremesh;
namespace SMS = CGAL::Surface_mesh_simplification;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Simplified {
  IndexedMesh mesh;
  double seconds = 0.0;
  nlohmann::json extra = nlohmann::json::object();  // method-specific figures and notes
};

// ---- CGAL Lindstrom-Turk edge collapse, stopped on the face count ----

// Counts the faces left: a collapse removes the faces on both sides of its edge that exist.
struct FaceCountingVisitor : SMS::Edge_collapse_visitor_base<SurfaceMesh> {
  long* faces = nullptr;
  void OnCollapsed(const Profile& profile, const vertex_descriptor&) {
    *faces -= (profile.left_face_exists() ? 1 : 0) + (profile.right_face_exists() ? 1 : 0);
  }
};

struct FaceCountStop {
  const long* faces = nullptr;
  long target = 0;
  template <class F, class Profile>
  bool operator()(const F&, const Profile&, std::size_t, std::size_t) const {
    return *faces <= target;
  }
};

Simplified cgalLindstromTurk(SurfaceMesh mesh, long target) {
  Simplified s;
  long faces = static_cast<long>(mesh.number_of_faces());
  FaceCountingVisitor visitor;
  visitor.faces = &faces;
  const FaceCountStop stop{&faces, target};
  using Placement = SMS::Bounded_normal_change_placement<SMS::LindstromTurk_placement<SurfaceMesh>>;
  const auto t0 = Clock::now();
  const int collapses = SMS::edge_collapse(
      mesh, stop,
      CGAL::parameters::get_cost(SMS::LindstromTurk_cost<SurfaceMesh>()).get_placement(Placement()).visitor(visitor));
  s.seconds = secondsSince(t0);
  mesh.collect_garbage();
  s.mesh = toIndexedMesh(mesh);
  s.extra["collapses"] = collapses;
  if (static_cast<long>(s.mesh.numFaces()) > target)
    s.extra["note"] = "stopped above the budget: no edge left that may collapse";
  return s;
}

// ---- meshoptimizer ----

#if SYMREMESH_HAVE_MESHOPTIMIZER
Simplified meshoptSimplify(const IndexedMesh& input, long target) {
  Simplified s;
  std::vector<float> positions;
  positions.reserve(3 * input.numVertices());
  for (const Vec3& p : input.positions)
    for (int i = 0; i < 3; ++i) positions.push_back(static_cast<float>(p[i]));
  std::vector<unsigned int> indices;
  indices.reserve(3 * input.numFaces());
  for (const auto& t : input.triangles)
    for (int v : t) indices.push_back(static_cast<unsigned int>(v));
  std::vector<unsigned int> out(indices.size());
  float resultError = 0.0f;
  const auto t0 = Clock::now();
  const std::size_t count =
      meshopt_simplify(out.data(), indices.data(), indices.size(), positions.data(), input.numVertices(),
                       3 * sizeof(float), 3 * static_cast<std::size_t>(target), 1.0f, 0, &resultError);
  s.seconds = secondsSince(t0);
  // Compact: the vertices the kept triangles use, at the input's own (double) positions.
  std::vector<int> index(input.numVertices(), -1);
  for (std::size_t i = 0; i + 2 < count; i += 3) {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const unsigned int v = out[i + k];
      if (index[v] < 0) {
        index[v] = static_cast<int>(s.mesh.positions.size());
        s.mesh.positions.push_back(input.positions[v]);
      }
      t[k] = index[v];
    }
    s.mesh.triangles.push_back(t);
  }
  s.extra["result_error"] = resultError;
  if (static_cast<double>(s.mesh.numFaces()) > 1.02 * static_cast<double>(target))
    s.extra["note"] = "meshopt_simplify stalled above the budget (its topology rules)";
  return s;
}
#endif

// ---- CGAL VSA, the proxy count searched ----

Simplified cgalVsa(const SurfaceMesh& mesh, long target, int maxRuns, int iterations) {
  Simplified best;
  double bestGap = std::numeric_limits<double>::infinity();
  const long maxK = static_cast<long>(mesh.number_of_faces());
  long k = std::clamp<long>(target / 3, 4, maxK);
  long below = 0, above = maxK + 1;  // proxy counts known to give too few / too many faces
  nlohmann::json steps = nlohmann::json::array();
  for (int run = 0; run < maxRuns; ++run) {
    const auto t0 = Clock::now();
    bench::CgalVsa vsa(mesh);
    vsa.seed(static_cast<int>(k));
    vsa.run(iterations);
    const bool polygonMesh = vsa.extractMesh();
    const double seconds = secondsSince(t0);
    IndexedMesh out = vsa.output();
    const long faces = static_cast<long>(out.numFaces());
    steps.push_back({{"proxies", k}, {"faces", faces}, {"seconds", seconds}});
    const double gap = std::abs(static_cast<double>(faces - target)) / static_cast<double>(target);
    if (faces > 0 && gap < bestGap) {
      bestGap = gap;
      best.mesh = std::move(out);
      best.seconds = seconds;
      best.extra["proxies"] = vsa.proxies();
      best.extra["polygon_mesh"] = polygonMesh;
    }
    if (bestGap <= 0.02) break;
    if (faces < target) below = std::max(below, k); else above = std::min(above, k);
    const double ratio = static_cast<double>(target) / static_cast<double>(std::max(1L, faces));
    long next = std::lround(static_cast<double>(k) * std::clamp(ratio, 0.25, 4.0));
    if (next <= below || next >= above) next = (below + std::min(above, maxK + 1)) / 2;
    next = std::clamp<long>(next, 1, maxK);
    if (next == k || next <= below || next >= above) break;
    k = next;
  }
  best.extra["search"] = steps;
  if (bestGap > 0.03) best.extra["note"] = "no proxy count within 3 % of the budget";
  return best;
}

std::vector<std::string> methods() {
  std::vector<std::string> m = {"repair", "cgal-lt", "cgal-vsa"};
#if SYMREMESH_HAVE_MESHOPTIMIZER
  m.push_back("meshopt");
#endif
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"peer_simplify: the C++ peers of benchmarks/peers/ at a face budget"};
  std::string method, input, output;
  long faces = 0;
  int vsaRuns = 8, vsaIterations = 30;
  bool listMethods = false;
  app.add_flag("--methods", listMethods, "list the methods of this build and exit");
  app.add_option("method", method, "repair, cgal-lt, meshopt or cgal-vsa");
  app.add_option("input", input, "input mesh (repaired first, as symremesh does)");
  app.add_option("output", output, "output mesh (.obj, .ply, .off)");
  app.add_option("--faces", faces, "face budget")->check(CLI::Range(4L, 100000000L));
  app.add_option("--vsa-runs", vsaRuns, "cgal-vsa: most runs of the proxy-count search")
      ->check(CLI::Range(1, 50))->capture_default_str();
  app.add_option("--vsa-iterations", vsaIterations, "cgal-vsa: Lloyd iterations per run")
      ->check(CLI::Range(0, 1000))->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (listMethods) {
    for (const std::string& m : methods()) std::cout << m << "\n";
    return 0;
  }
  try {
    const std::vector<std::string> known = methods();
    if (std::find(known.begin(), known.end(), method) == known.end())
      throw UsageError("unknown or unavailable method '" + method + "' (see --methods)");
    if (input.empty() || output.empty()) throw UsageError("an input and an output mesh are needed");
    if (method != "repair" && faces <= 0) throw UsageError(method + " needs --faces N");
    meshFormatFromPath(output);

    // Read and repair, as every method's input is.
    const RepairResult repaired = repairMesh(readMeshFile(input));
    const IndexedMesh indexed = toIndexedMesh(repaired.mesh);
    const long inputFaces = static_cast<long>(indexed.numFaces());

    Simplified s;
    if (method == "repair") {
      s.mesh = indexed;
    } else if (faces >= inputFaces) {
      s.mesh = indexed;  // the budget is all faces: nothing to simplify
      s.extra["note"] = "budget not below the input's faces: the input as it is";
    } else if (method == "cgal-lt") {
      s = cgalLindstromTurk(repaired.mesh, faces);
#if SYMREMESH_HAVE_MESHOPTIMIZER
    } else if (method == "meshopt") {
      s = meshoptSimplify(indexed, faces);
#endif
    } else {
      s = cgalVsa(repaired.mesh, faces, vsaRuns, vsaIterations);
    }
    if (s.mesh.triangles.empty()) throw ProcessingError(method + " produced no face");
    writeMeshFile(output, s.mesh);

    nlohmann::json line = s.extra;
    line["method"] = method;
    line["input_faces"] = inputFaces;
    line["faces"] = static_cast<long>(s.mesh.numFaces());
    line["seconds"] = s.seconds;
    if (method != "repair") line["target_faces"] = faces;
    std::cout << line.dump() << "\n";
    return 0;
  } catch (const Error& e) {
    std::cerr << "peer_simplify: " << e.what() << "\n";
    return static_cast<int>(e.exitCode());
  } catch (const std::exception& e) {
    std::cerr << "peer_simplify: " << e.what() << "\n";
    return 1;
  }
}
