// Evaluation of a simplified mesh against its original: two-sided RMS and Hausdorff surface
// distance, the symmetry error for each plane (REFERENCE.md §4), the share of the result's
// vertices that have an exact mirror partner, and validity flags. Distances are measured between
// area-uniform samples (fixed seed) and CGAL AABB trees, and divided by the original's
// bounding-box diagonal.
#pragma once

#include "symremesh/core/plane.h"
#include "symremesh/core/types.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace symremesh {

struct EvaluateOptions {
  int samples = 100000;        // area-uniform samples per surface (>= 100)
  std::uint64_t seed = 1;      // sampling seed: the same seed gives the same figures
  bool selfIntersections = true;  // test the result for self-intersections (CGAL PMP)
  // A result vertex v is paired when a result vertex lies within this distance of its reflection
  // R(v) (fraction of the original's diagonal; a vertex that close to the plane is its own partner).
  double pairTolerance = 1e-9;
  // The supported region: the result vertices whose reflection lies within this distance of the
  // original's surface (fraction of the diagonal; MirrorMapOptions::supportDistance's default).
  double supportDistance = 0.01;
  void validate() const;       // throws UsageError
};

// Topological and geometric validity of one mesh.
struct MeshStats {
  long vertices = 0;
  long faces = 0;
  long components = 0;        // edge-connected components
  long borderEdges = 0;
  long nonManifoldEdges = 0;  // edges with more than two faces
  long nonManifoldVertices = 0;  // vertices whose faces form more than one fan
  long misorientedEdges = 0;  // interior edges used twice in the same direction
  long degenerateFaces = 0;   // zero-area faces (relative to the longest edge)
  bool manifold = false;      // no non-manifold edges or vertices
  bool oriented = false;      // manifold and consistently oriented
  bool closed = false;        // manifold without border
  std::optional<bool> selfIntersecting;  // unknown when not tested or not manifold
};

// The symmetry error of a result on a subset of its faces, over the diagonal.
struct SelectedSymmetryError {
  double rms = 0.0;           // RMS over the result's samples on those faces (as symmetryError)
  double max = 0.0;           // largest distance from a reflected vertex of those faces to the
                              // result: corresponding points are exact mirror images, so
                              // anything above round-off is a point that did not pair
  double faceFraction = 0.0;  // the share of the result's faces selected
};

// Exact mirror partners among the result's vertices (those used by a face) for one plane.
struct PairedVertices {
  double pairedFraction = 0.0;           // vertices with a partner within pairTolerance (0 if none)
  double supportedVertexFraction = 0.0;  // vertices in the supported region (supportDistance)
  std::optional<double> supportedPairedFraction;  // paired share of those (none where none is)
};

struct EvaluateResult {
  double rmsd = 0.0;            // two-sided RMS distance / diagonal
  double hausdorff = 0.0;       // two-sided max sample distance / diagonal
  double rmsForward = 0.0;      // original samples to result / diagonal
  double rmsBackward = 0.0;     // result samples to original / diagonal
  std::vector<double> symmetryErrorResult;    // per plane, of the result
  std::vector<double> symmetryErrorOriginal;  // per plane, of the original (for reference)
  // Per plane, with selectedFaces: on the selected faces (none where no face with area is).
  std::vector<std::optional<SelectedSymmetryError>> symmetryErrorSelected;
  std::vector<PairedVertices> pairedVertices;  // per plane, of the result
  double diagonal = 0.0;        // the original's bounding-box diagonal
  MeshStats original;
  MeshStats result;
};

// Computes MeshStats of `mesh` (self-intersections when asked and the mesh is manifold).
MeshStats meshStats(const IndexedMesh& mesh, bool testSelfIntersections);

// RMS over area-uniform samples of `mesh` of the distance from the reflected sample to `mesh`,
// divided by `diagonal` (the mesh's own when 0).
double symmetryError(const IndexedMesh& mesh, const Plane& plane, int samples, std::uint64_t seed,
                     double diagonal = 0.0);

// Per-vertex symmetry deviation (the paper's Figure 8): the distance from the reflection of each
// vertex of `mesh` to `mesh`, divided by `diagonal` (the mesh's own when 0).
std::vector<float> symmetryDeviation(const IndexedMesh& mesh, const Plane& plane, double diagonal = 0.0);

// The vertices of `mesh` used by a face that have no exact mirror partner about `plane`: no
// vertex within tolerance x the diagonal of the reflection, and not that close to the plane
// (EvaluateOptions::pairTolerance's meaning). diagonal <= 0: the mesh's own.
std::vector<int> unpairedVertices(const IndexedMesh& mesh, const Plane& plane, double tolerance = 1e-9,
                                  double diagonal = 0.0);

// Evaluates `result` against `original` for the given planes. With `selectedFaces` (one flag
// vector per plane, one flag per face of `result`, e.g. the faces of proxies that hold a patch on
// each side of that plane) the result's symmetry error is also measured on those faces alone
// (EvaluateResult::symmetryErrorSelected), from the same samples and distance queries.
EvaluateResult evaluate(const IndexedMesh& original, const IndexedMesh& result,
                        const std::vector<Plane>& planes, const EvaluateOptions& options = {},
                        const std::vector<std::vector<char>>& selectedFaces = {});

}  // namespace symremesh
