// detectSymmetries: the whole detect stage in one call (Golovinskiy et al. 2007 §3.1 on top of
// Podolak et al. 2006; REFERENCE.md §1). Everything runs on the mesh moved into its principal
// frame (principal_frame.h), which is the same for every pose of the input; the planes are moved
// back at the end. Phases, each timed:
//   voxelise  area-uniform samples -> grid functions at the coarse level and at gridSize
//   transform S over the whole hemisphere at the coarse level (FFT self-convolution per direction)
//   maxima    local maxima with wrap + NMS -> candidates, plus the maxima of each large part's own
//             coarse transform when the mesh has several large parts
//   refine    ISP on each candidate (sub-voxel accuracy), duplicates merged, then each refined
//             against the surface itself towards exactness and measured (symmetry error,
//             strength), the strongest kept, score = S at gridSize for the refined plane (the fine
//             grid's work is spent only there), sorted by strength (exact-aware)
//   support   per-face and total support of the kept planes
#include "symremesh/detect/detect.h"

#include "symremesh/core/errors.h"
#include "symremesh/core/parallel.h"
#include "symremesh/detect/grid_function.h"
#include "symremesh/detect/nearest_samples.h"
#include "symremesh/detect/plane_refinement.h"
#include "symremesh/detect/plane_support.h"
#include "symremesh/detect/principal_frame.h"
#include "symremesh/detect/principal_planes.h"
#include "symremesh/detect/surface_projection.h"
#include "symremesh/detect/surface_refinement.h"
#include "symremesh/detect/symmetry_error.h"
#include "symremesh/detect/surface_sampling.h"
#include "symremesh/detect/symmetry_transform.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <ostream>
#include <string>

namespace symremesh {

void DetectOptions::validate() const {
  if (gridSize < 32 || gridSize > 512) {
    throw UsageError("grid size must be in [32, 512], got " + std::to_string(gridSize));
  }
  if (maxPlanes < 1 || maxPlanes > 64) {
    throw UsageError("max planes must be in [1, 64], got " + std::to_string(maxPlanes));
  }
  if (coarseGridSize < 24 || coarseGridSize > gridSize) {
    throw UsageError("coarse grid size must be in [24, gridSize], got " + std::to_string(coarseGridSize));
  }
  if (coarseLineStride < 1 || coarseLineStride > 4) throw UsageError("coarse line stride must be in [1, 4]");
  if (coarseDirections < 16 || coarseDirections > 100000) {
    throw UsageError("coarse directions must be in [16, 100000]");
  }
  if (candidatesPerPlane < 1 || candidatesPerPlane > 16) {
    throw UsageError("candidates per plane must be in [1, 16]");
  }
  if (!(sigmaVoxels >= 0.5 && sigmaVoxels <= 8.0)) throw UsageError("sigma must be in [0.5, 8] voxels");
  if (surfaceSamples < 1000 || surfaceSamples > 10000000) {
    throw UsageError("surface samples must be in [1000, 10^7]");
  }
  if (!(minScoreFraction >= 0.0 && minScoreFraction <= 1.0)) {
    throw UsageError("min score fraction must be in [0, 1]");
  }
}

namespace {

constexpr std::uint64_t kGridSeed = 0x5EED0001;
constexpr std::uint64_t kSurfaceSeed = 0x5EED0002;
constexpr std::uint64_t kQuerySeed = 0x5EED0003;
constexpr double kGridSamplesPerVoxelArea = 4.0;  // splat density at the finest level
constexpr int kQueryFraction = 8;                 // ISP reflects 1/8 as many points as there are samples
constexpr double kDuplicateAngle = 3.0 * 3.14159265358979323846 / 180.0;  // after refinement
constexpr double kPartAreaFraction = 0.15;  // parts this large get their own candidates
constexpr double kDuplicateOffset = 0.02;                                  // fraction of diagonal

// Parts: connected components by shared vertex indices (union-find). Returns each face's part.
std::vector<int> faceParts(const IndexedMesh& mesh, int& count) {
  std::vector<int> parent(mesh.numVertices());
  for (std::size_t v = 0; v < parent.size(); ++v) parent[v] = static_cast<int>(v);
  auto find = [&parent](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& t : mesh.triangles) {
    for (int k = 1; k < 3; ++k) {
      const int a = find(t[0]), b = find(t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<int> label(mesh.numVertices(), -1);
  std::vector<int> part(mesh.numFaces());
  count = 0;
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
    const int root = find(mesh.triangles[f][0]);
    if (label[root] < 0) label[root] = count++;
    part[f] = label[root];
  }
  return part;
}

// Grid sizes: the coarse level, then gridSize when it is finer.
std::vector<int> levelSizes(int coarse, int fine) {
  std::vector<int> sizes{coarse};
  if (fine > coarse) sizes.push_back(fine);
  return sizes;
}

}  // namespace

DetectResult detectSymmetries(const IndexedMesh& input, const DetectOptions& options,
                              const ProgressCallback& progress) {
  options.validate();
  DetectResult result;
  StageClock clock(result.timings);

  // Phase 0: the input, checked, then moved into its principal frame (principal_frame.h): from
  // here on everything is computed on `mesh`, which is the same in every pose of the input, and
  // the planes are moved back at the end. Bounding box and sphere of the vertices faces use.
  if (input.numFaces() == 0) throw InputError("mesh has no faces");
  for (const auto& t : input.triangles) {
    for (int v : t) {
      if (v < 0 || static_cast<std::size_t>(v) >= input.numVertices()) {
        throw InputError("face refers to vertex " + std::to_string(v) + " which does not exist");
      }
      if (!input.positions[v].allFinite()) throw InputError("mesh has a non-finite vertex");
    }
  }
  const PrincipalFrame frame = principalFrame(input);
  const IndexedMesh mesh = inFrame(input, frame);
  std::vector<Vec3> used;
  used.reserve(mesh.numFaces() * 3);
  for (const auto& t : mesh.triangles) {
    for (int v : t) used.push_back(mesh.positions[v]);
  }
  const BoundingBox box = boundingBox(used);
  const double diagonal = box.diagonal();
  const Vec3 center = box.center();
  double radius = 0.0;
  for (const Vec3& p : used) radius = std::max(radius, (p - center).norm());
  used.clear();
  used.shrink_to_fit();
  const double area = surfaceArea(mesh);
  if (!(area > 0.0) || !(diagonal > 0.0)) throw InputError("mesh has zero area");

  // Phase 1 (voxelise): samples and the grid function of every level.
  reportProgress(progress, "voxelise", 0.0);
  const std::vector<int> sizes = levelSizes(options.coarseGridSize, options.gridSize);
  const double fineScale = 0.4 * options.gridSize / radius;
  const double gridSampleCount =
      std::clamp(kGridSamplesPerVoxelArea * area * fineScale * fineScale, 20000.0, 4.0e6);
  const SurfaceSamples gridSamples =
      sampleSurface(mesh, static_cast<std::size_t>(gridSampleCount), kGridSeed);
  std::vector<GridFunction> grids;
  for (int size : sizes) {
    GridFunctionOptions gridOptions;
    gridOptions.gridSize = size;
    gridOptions.sigmaVoxels = options.sigmaVoxels;
    grids.push_back(computeGridFunction(gridSamples, center, radius, gridOptions));
  }
  const SurfaceSamples surface =
      sampleSurface(mesh, static_cast<std::size_t>(options.surfaceSamples), kSurfaceSeed);
  reportProgress(progress, "voxelise", 1.0);
  clock.lap("voxelise");

  // Phase 2 (transform): the whole hemisphere at the coarse level.
  reportProgress(progress, "transform", 0.0);
  std::vector<std::unique_ptr<SymmetryTransform>> transforms;  // coarse and finest
  for (const GridFunction& g : grids) transforms.push_back(std::make_unique<SymmetryTransform>(g));
  const SymmetryTransform& coarse = *transforms.front();
  const std::vector<Vec3> hemisphere = hemisphereDirections(options.coarseDirections);
  const auto coarseStart = std::chrono::steady_clock::now();
  const std::vector<float> coarseValues = coarse.evaluate(hemisphere, options.coarseLineStride);
  result.levels.push_back({sizes.front(), static_cast<int>(hemisphere.size()),
                           secondsSince(coarseStart)});
  if (options.keepTransform) {
    result.transform.gridSize = sizes.front();
    result.transform.center = frame.rotation.transpose() * center + frame.origin;
    for (const Vec3& d : hemisphere) result.transform.directions.push_back(frame.rotation.transpose() * d);
    result.transform.offsets.resize(coarse.numOffsets());
    for (int m = 0; m < coarse.numOffsets(); ++m) result.transform.offsets[m] = coarse.relativeOffset(m);
    result.transform.values = coarseValues;
  }
  reportProgress(progress, "transform", 1.0);
  clock.lap("transform");

  // Phase 3 (maxima): local maxima of the coarse hemisphere, non-maximum suppressed.
  PrincipalPlanesOptions maximaOptions;
  maximaOptions.minFraction = options.minScoreFraction;
  maximaOptions.maxCandidates = options.maxPlanes * options.candidatesPerPlane;
  const std::vector<TransformMaximum> maxima =
      findPrincipalPlanes(hemisphere, coarseValues, coarse.numOffsets(),
                          hemisphereSpacing(options.coarseDirections), maximaOptions);
  std::vector<Plane> starts;
  for (const TransformMaximum& m : maxima) {
    const Vec3& normal = hemisphere[m.direction];
    starts.emplace_back(normal, normal.dot(center) + coarse.relativeOffset(m.offset));
  }

  // Phase 3b: parts. A part's own symmetry is rarely a maximum of the whole shape's transform
  // (the global transform mixes the parts: beside another part, a part's plane tilted by a few
  // degrees can score higher than its true one), so every part
  // holding at least kPartAreaFraction of the area, when there are two or more, adds the maxima
  // of its own coarse transform. Soups (no shared vertices) have no such parts and pay nothing.
  int partCount = 0;
  const std::vector<int> part = faceParts(mesh, partCount);
  std::vector<double> partArea(partCount, 0.0);
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) partArea[part[f]] += triangleArea(mesh, f);
  std::vector<int> bigParts;
  for (int p = 0; p < partCount; ++p) {
    if (partArea[p] >= kPartAreaFraction * area) bigParts.push_back(p);
  }
  if (bigParts.size() >= 2) {
    for (int p : bigParts) {
      SurfaceSamples own;
      for (std::size_t s = 0; s < gridSamples.points.size(); ++s) {
        if (part[gridSamples.faces[s]] == p) own.points.push_back(gridSamples.points[s]);
      }
      if (own.points.empty()) continue;
      const BoundingBox partBox = boundingBox(own.points);
      const Vec3 partCenter = partBox.center();
      double partRadius = 0.0;
      for (const Vec3& q : own.points) partRadius = std::max(partRadius, (q - partCenter).norm());
      if (!(partRadius > 0.0)) continue;
      GridFunctionOptions gridOptions;
      gridOptions.gridSize = sizes.front();
      gridOptions.sigmaVoxels = options.sigmaVoxels;
      const GridFunction g = computeGridFunction(own, partCenter, partRadius, gridOptions);
      const SymmetryTransform t(g);
      const std::vector<float> values = t.evaluate(hemisphere, options.coarseLineStride);
      PrincipalPlanesOptions partOptions = maximaOptions;
      partOptions.maxCandidates = options.candidatesPerPlane;
      for (const TransformMaximum& m : findPrincipalPlanes(hemisphere, values, t.numOffsets(),
                                                           hemisphereSpacing(options.coarseDirections),
                                                           partOptions)) {
        const Vec3& normal = hemisphere[m.direction];
        starts.emplace_back(normal, normal.dot(partCenter) + t.relativeOffset(m.offset));
      }
    }
  }
  reportProgress(progress, "maxima", 1.0);
  clock.lap("maxima");

  // Phase 4 (refine): ISP from every candidate (sub-voxel accuracy; a candidate a few degrees off
  // still converges), duplicates merged after refinement, the planes that map the most surface
  // onto itself kept, each scored by S at the finest grid.
  reportProgress(progress, "refine", 0.0);
  const NearestSampleIndex index(surface.points);
  const SurfaceSamples queries =
      sampleSurface(mesh, static_cast<std::size_t>(options.surfaceSamples / kQueryFraction), kQuerySeed);
  // Candidates are independent: refined in parallel, each by a pure function of its start.
  std::vector<RefinedPlane> refined(starts.size());
  parallelFor(starts.size(), [&](std::size_t ci) {
    refined[ci] = refinePlane(starts[ci], queries, index, surface.normals, surface.areaPerSample,
                              diagonal, RefinementOptions{});
    refined[ci].plane = refined[ci].plane.canonical();
  }, 1);
  reportProgress(progress, "refine", 0.5);
  // Distinct candidates: in order of support, then of the coarse rank (stable sort), those within
  // kDuplicateAngle and kDuplicateOffset of a better-supported one merged into it.
  std::vector<std::size_t> order(refined.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&refined](std::size_t a, std::size_t b) {
    return refined[a].support > refined[b].support;
  });
  const double bestSupport = order.empty() ? 0.0 : refined[order.front()].support;
  auto duplicateOf = [diagonal](const Plane& a, const Plane& b) {
    return a.angleTo(b) < kDuplicateAngle && a.offsetDistanceTo(b) < kDuplicateOffset * diagonal;
  };
  std::vector<SymmetryPlane> distinct;
  for (std::size_t i : order) {
    const RefinedPlane& candidate = refined[i];
    if (candidate.support < options.minScoreFraction * bestSupport) continue;
    bool duplicate = false;
    for (const SymmetryPlane& kept : distinct) duplicate = duplicate || duplicateOf(kept.plane, candidate.plane);
    if (duplicate) continue;
    SymmetryPlane plane;
    plane.plane = candidate.plane;
    plane.support = candidate.support;
    distinct.push_back(std::move(plane));
  }
  // Every distinct candidate refined against the surface itself towards exactness, with its
  // symmetry error and strength (the ranking measure; surface_refinement.h, symmetry_error.h), in
  // parallel; the strongest maxPlanes kept. Selecting by strength rather than by the ISP's
  // support lets an exact symmetry through when an approximate one of equal support is beside it
  // and still prefers the true planes of parts in a scene over scene-scale approximate
  // ones (the reason selection is not by score: docs/detect.md).
  const SurfaceProjection projection(mesh);
  const SymmetryMeasure measure(queries, index, surface.faces, std::sqrt(surface.areaPerSample),
                                projection, diagonal, SymmetryErrorOptions{});
  std::vector<SurfaceRefinedPlane> exact(distinct.size());
  parallelFor(distinct.size(), [&](std::size_t i) {
    exact[i] = refineOnSurface(distinct[i].plane, measure, SurfaceRefinementOptions{});
  }, 1);
  for (std::size_t i = 0; i < distinct.size(); ++i) {
    distinct[i].plane = exact[i].plane.canonical();
    distinct[i].residual = exact[i].error.error / diagonal;
    distinct[i].strength = exact[i].error.strength;
  }
  std::stable_sort(distinct.begin(), distinct.end(), [](const SymmetryPlane& a, const SymmetryPlane& b) {
    return a.strength > b.strength;
  });
  for (SymmetryPlane& candidate : distinct) {
    if (static_cast<int>(result.planes.size()) >= options.maxPlanes) break;
    bool duplicate = false;
    for (const SymmetryPlane& kept : result.planes) duplicate = duplicate || duplicateOf(kept.plane, candidate.plane);
    if (!duplicate) result.planes.push_back(std::move(candidate));
  }
  reportProgress(progress, "refine", 0.9);
  // Scores at the finest grid (one direction per plane, evaluated in parallel).
  const SymmetryTransform& finest = *transforms.back();
  {
    const auto levelStart = std::chrono::steady_clock::now();
    std::vector<Vec3> normals;
    for (const SymmetryPlane& p : result.planes) normals.push_back(p.plane.normal());
    const std::vector<float> rows = finest.evaluate(normals);
    for (std::size_t i = 0; i < result.planes.size(); ++i) {
      result.planes[i].score = finest.interpolate(rows.data() + i * finest.numOffsets(),
                                                  result.planes[i].plane);
    }
    if (transforms.size() > 1) {
      result.levels.push_back({sizes.back(), static_cast<int>(normals.size()), secondsSince(levelStart)});
    }
  }
  // Strongest first (exact-aware), then by score; ties by the canonical normal and offset, so
  // the order never depends on timing.
  std::sort(result.planes.begin(), result.planes.end(), [](const SymmetryPlane& a, const SymmetryPlane& b) {
    if (a.strength != b.strength) return a.strength > b.strength;
    if (a.score != b.score) return a.score > b.score;
    const Vec3& na = a.plane.normal();
    const Vec3& nb = b.plane.normal();
    for (int k = 0; k < 3; ++k) {
      if (na[k] != nb[k]) return na[k] < nb[k];
    }
    return a.plane.offset() < b.plane.offset();
  });
  reportProgress(progress, "refine", 1.0);
  clock.lap("refine");

  // Phase 5 (support): per-face and total support of the kept planes.
  const SupportMeasure supportMeasure(mesh, surface, index, queries, diagonal, SupportOptions{});
  parallelFor(result.planes.size(), [&](std::size_t i) {
    SymmetryPlane& plane = result.planes[i];
    PlaneSupport s = supportMeasure.measure(plane.plane);
    plane.support = s.support;
    plane.faceSupport = std::move(s.faceSupport);
  }, 1);
  reportProgress(progress, "support", 1.0);
  clock.lap("support");

  // The planes in input coordinates.
  for (SymmetryPlane& p : result.planes) p.plane = frame.planeToInput(p.plane).canonical();
  return result;
}

void writeTransform(const TransformDump& dump, std::ostream& out) {
  // Little-endian binary (docs/detect.md): magic, version, sizes, centre, directions, offsets, values.
  auto writeU32 = [&out](std::uint32_t v) {
    unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                          static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
    out.write(reinterpret_cast<const char*>(b), 4);
  };
  auto writeF64 = [&writeU32](double d) {
    std::uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    writeU32(static_cast<std::uint32_t>(bits));
    writeU32(static_cast<std::uint32_t>(bits >> 32));
  };
  auto writeF32 = [&writeU32](float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    writeU32(bits);
  };
  if (dump.values.size() != dump.directions.size() * dump.offsets.size()) {
    throw ProcessingError("transform dump: values do not match directions x offsets");
  }
  out.write("SRTF", 4);
  writeU32(1);
  writeU32(static_cast<std::uint32_t>(dump.gridSize));
  writeU32(static_cast<std::uint32_t>(dump.directions.size()));
  writeU32(static_cast<std::uint32_t>(dump.offsets.size()));
  for (int k = 0; k < 3; ++k) writeF64(dump.center[k]);
  for (const Vec3& d : dump.directions) {
    for (int k = 0; k < 3; ++k) writeF64(d[k]);
  }
  for (double o : dump.offsets) writeF64(o);
  for (float v : dump.values) writeF32(v);
  if (!out) throw OutputError("could not write the transform dump");
}

}  // namespace symremesh
