// Chords and secondary points (paper §3.3; REFERENCE.md §3). A chord is a path of boundary edges
// between two anchors (equal for a closed chord); its secondary points come from a recursive split
// at the vertex farthest from the chord segment, while that distance (optionally times the sine of
// the dihedral angle between its two patches) exceeds a fraction of the bounding-box diagonal.
// Corresponding chords (endpoints and patches mirror images) get corresponding, exactly mirrored
// secondary points: the nearest symmetric vertex on the partner chord.
#pragma once

#include "symremesh/remesh/anchors.h"

#include <limits>
#include <vector>

namespace symremesh {

struct Chord {
  std::vector<int> path;          // mesh vertices; front and back are anchors
  std::vector<double> arc;        // arc length from the front at each path index
  int left = -1;                  // patch left of the path direction (owns path[i] -> path[i+1])
  int right = -1;                 // patch on the other side, -1 on a mesh border
  std::vector<int> pointIndices;  // ascending path indices that carry points (front and back)
  int partner = -1;               // the corresponding chord, may be itself, or -1
  int plane = -1;                 // the plane mapping it onto its partner
  bool closed() const { return path.front() == path.back(); }
};

struct ChordSet {
  std::vector<Chord> chords;
  std::vector<int> chordOfVertex;  // per vertex: chord whose interior it lies in, or -1
  std::vector<int> indexOnChord;   // per vertex: its index in that chord's path
  // Farthest a chord vertex may lie from the reflected point it is paired with (mesh units; set
  // by matchChords): corresponding chords of halves that are not mirror images (a bunny's ears)
  // must not pair their points, or mirroring would put both in mid-air.
  double pairDistance = std::numeric_limits<double>::infinity();
};

// Traces the chords between anchors. A boundary cycle without anchors gets one (the vertex
// farthest from the cycle's centroid, and its mirror images), which is why `isAnchor` is in-out;
// a chord traced before that has such a mirror image inside splits there, so no chord has an
// anchor inside.
ChordSet traceChords(const PatchMesh& mesh, std::vector<char>& isAnchor);

// Pairs chords whose endpoints correspond and whose patches reflect onto each other; their points
// pair only within `matchDistance` x the diagonal of the reflected point (infinite: always).
void matchChords(const PatchMesh& mesh, const MeshPoints& points, ChordSet& chords,
                 double matchDistance = std::numeric_limits<double>::infinity());

// Adds the secondary points of every chord (split threshold `chordError` x the diagonal, dihedral
// weighting optional); closed chords get at least two, parallel chords at least one.
void placeSecondaryPoints(const PatchMesh& mesh, double chordError, bool dihedralWeight,
                          ChordSet& chords, MeshPoints& points);

// Makes path index `index` of `chord` a secondary point (and its image on the partner chord);
// returns the number of points added.
int insertChordPoint(const PatchMesh& mesh, ChordSet& chords, MeshPoints& points, int chord, int index);

}  // namespace symremesh
