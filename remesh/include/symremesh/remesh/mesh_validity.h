// Validity of the dual mesh and its local repair (issue 5: the output is always a 2-manifold,
// consistently oriented, closed where the input is closed, free of degenerate faces and of
// self-intersections). The checks: every directed edge once, every undirected edge in at most two
// faces, one fan per vertex, border edges exactly on the mesh borders' chords, per component one
// piece with the input's Euler characteristic, no face of height below kDegenerateHeight x diagonal,
// no intersecting faces (CGAL PMP's rules, face_intersections.h), no fold (a triangle two patches
// both produced), and, once all that holds, no mesh vertex farther than maxDeviation from the
// output (a lost feature). The repair adds points where the dual broke — a point inside each side
// of a fold, at the vertex of a lost feature, at the mesh face behind an intersecting triangle,
// interior points at the farthest vertex of the broken cells, chord points on long chord pieces,
// mirrored when the patch has a mirror — so the broken proxy is re-triangulated finer; a proxy
// that keeps breaking falls back to all of its vertices (its original triangles).
#pragma once

#include "symremesh/remesh/triangulate.h"

#include <array>
#include <string>
#include <vector>

namespace symremesh {

class IncrementalIntersections;  // face_intersections.h

constexpr double kDegenerateHeight = 1e-9;

struct ValidityCheck {
  int nonManifoldEdges = 0;    // directed edge repeated or undirected edge in three or more faces
  int nonManifoldVertices = 0; // more than one fan
  int wrongBorderEdges = 0;    // border edge not on a mesh border, or a mesh border edge missing
  int topologyMismatches = 0;  // components split, merged, lost or with another Euler characteristic
  int degenerateFaces = 0;
  int folds = 0;               // triangles two patches produced with opposite orientations
  int deviatingPatches = 0;    // patches with a vertex beyond maxDeviation from the output
  std::vector<int> farVertices;  // per deviating patch, its vertex farthest from the output
  int selfIntersections = 0;   // intersecting face pairs
  std::vector<int> badPatches; // sorted, unique
  std::vector<int> badPoints;  // sorted, unique
  std::vector<int> intersectingPoints;  // points of intersecting faces, sorted
  std::vector<int> foldFaces;  // per fold, the mesh face of each patch that carried it
  std::vector<int> intersectingFaces;  // the mesh faces that produced intersecting triangles
  std::vector<std::array<Vec3, 2>> intersectionBoxes;  // per intersecting pair, its box (min, max)

  bool valid() const {
    return nonManifoldEdges == 0 && nonManifoldVertices == 0 && wrongBorderEdges == 0 &&
           topologyMismatches == 0 && degenerateFaces == 0 && folds == 0 &&
           selfIntersections == 0 && deviatingPatches == 0;
  }
  std::string summary() const;
};

// Checks `dual` (positions from `points`). Self-intersections are only tested (when
// `selfIntersections`) once the combinatorial checks pass.
ValidityCheck checkDualMesh(const PatchMesh& mesh, const ChordSet& chords, const MeshPoints& points,
                            const DualMesh& dual, bool selfIntersections = true, double maxDeviation = 0.0);

// The geometric half of checkDualMesh, for moves of the points of a mesh whose connectivity is
// valid: the points of degenerate faces and (when `intersections` is given and none is degenerate)
// of intersecting faces, sorted. `intersections` holds dual.faces and re-tests only the faces whose
// points moved since its previous call.
std::vector<int> geometricDefectPoints(const MeshPoints& points, const DualMesh& dual, double diagonal,
                                       IncrementalIntersections* intersections);

// Collapses the shortest edge of every degenerate face where the link condition allows it (the
// point of higher rank merges into the other, so mirrored faces collapse alike); returns the
// number of collapses.
int collapseDegenerateFaces(const PatchMesh& mesh, const MeshPoints& points, DualMesh& dual);

// Whether faces of `mesh` near the boxes `regions` (min, max corners; a face is near when its box
// meets a region grown by `margin` on every side) intersect each other (CGAL PMP's test on those
// faces alone): used to excuse the self-intersections of an output where its input already has
// some, without testing the whole input.
bool selfIntersectsNear(const SurfaceMesh& mesh, const std::vector<std::array<Vec3, 2>>& regions,
                        double margin);

// Per-patch repair state: how often each patch broke.
struct RepairState {
  std::vector<int> level;        // per patch
  std::vector<char> full;        // per patch: every vertex of it is a point (its input triangles)
  int addedPoints = 0;
  int retriangulated = 0;        // patch repairs performed
  int fullFallbacks = 0;         // patches replaced by all their vertices
  int revertedPoints = 0;        // points of intersecting faces moved back to their mesh vertex
};

// Repairs the defects of `check`: points of intersecting faces first go back to their mesh vertex;
// broken patches where nothing moved get points (and their mirrors). Returns the number of
// changes (0: nothing left to try).
int repairAtDefects(const PatchMesh& mesh, const VertexLabels& labels, const ValidityCheck& check,
                    ChordSet& chords, MeshPoints& points, RepairState& state);

}  // namespace symremesh
