// The Dijkstra dual triangulation (paper §3.4; REFERENCE.md §3): every mesh vertex gets the label
// of a point (anchor, secondary or interior point). Chord vertices take the nearer point along
// their chord, so both patches of a chord agree on it; the vertices inside a patch take the label
// of the nearest boundary vertex by a length-weighted multi-source Dijkstra that never leaves the
// patch (a discrete Voronoi diagram per proxy). A face with three different labels becomes an
// output triangle. This is a contraction of every label's cell to its point, so when the cells are
// disks that meet properly the output has the topology of the input; mesh_validity checks that.
#pragma once

#include "symremesh/remesh/chords.h"

#include <array>
#include <vector>

namespace symremesh {

struct VertexLabels {
  std::vector<int> label;          // per vertex: point index
  std::vector<double> distance;    // per vertex: length of its path to the point
  std::vector<char> flooded;       // per vertex: labelled by the flood (patch interior, not a point)
};

// Equal distances are broken by MeshPoints::rank, so mirrored patches flood alike.
VertexLabels labelVertices(const PatchMesh& mesh, const ChordSet& chords, const MeshPoints& points);

// Copies the labels of every leading vertex onto its mirror vertex (label -> its partner), so that
// mirrored patches get mirrored cells even where the mesh is only symmetric up to rounding.
// The leading side is the lower patch index (lower chord index on chords). Called by labelVertices.
void symmetrizeLabels(const PatchMesh& mesh, const ChordSet& chords, const MeshPoints& points,
                      VertexLabels& labels);

struct DualMesh {
  std::vector<std::array<int, 3>> faces;  // point indices, oriented as the mesh
  std::vector<int> facePatch;             // patch of the mesh face each came from
  std::vector<int> faceSource;            // a mesh face that carried its three labels (for a
                                          // mirrored follower triangle: the lead's face)
  std::vector<int> mergedInto;            // per point: the point a collapse merged it into, or -1
  // Dropped bubbles: a triangle that two patches both produced, with opposite orientations (a
  // thin fold such as an ear whose front and back patches share every point). The fold's volume
  // is lost, so mesh_validity reports it and the repair adds points there.
  struct Fold {
    std::array<int, 3> points;   // the dropped triangle, sorted
    std::array<int, 2> patches;  // the two patches that produced it
    std::array<int, 2> faces;    // a mesh face of each that carried its three labels
  };
  std::vector<Fold> folds;

  // Drops the faces flagged in `drop` (one flag per face), keeping the others' order.
  void dropFaces(const std::vector<char>& drop);

  // The point that stands for `p` after collapses.
  int resolve(int p) const {
    while (p < static_cast<int>(mergedInto.size()) && mergedInto[p] >= 0) p = mergedInto[p];
    return p;
  }
};

// The faces with three labels. A triangle that appears with both orientations is dropped (a
// collapsed bubble, recorded in `folds`); repeats of one orientation are kept once.
DualMesh dualTriangles(const PatchMesh& mesh, const VertexLabels& labels);

// Replaces the triangles of every following patch (the higher index of a mirror pair) by the
// mirror images of its leading patch's triangles, where the pair's chords and points all
// correspond: the output is then exactly symmetric there even where the two halves of the mesh
// are tessellated differently. `allowed` (per lead patch, empty = all) switches pairs off.
// Returns the number of patches replayed.
int mirrorFollowingPatches(const PatchMesh& mesh, const ChordSet& chords, const MeshPoints& points,
                           DualMesh& dual, const std::vector<char>& allowed = {});

}  // namespace symremesh
