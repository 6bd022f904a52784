// Anchor clusters: corresponding junctions whose patch topology differs across a plane. Where four
// patches meet at one vertex on one side, a differently tessellated other side usually has two
// three-patch junctions a few edges apart, joined by a short boundary; the anchor pairing (which
// needs the reflected configuration at one vertex) leaves all three unpaired, and so do the chords
// that end there. A cluster is a set of unpaired anchors joined by short chords; two clusters
// whose patches together reflect onto each other (and whose centroids do, within the match
// distance) correspond: each becomes one point (its member vertices all map to it, the short
// chords inside collapse) and the two points pair. A cluster that reflects onto itself (two
// plane vertices where one symmetric proxy's boundary meets the plane at different vertices on
// the two sides) becomes one point on the plane. Not in the paper (§3.3 pairs single vertices).
#pragma once

#include "symremesh/remesh/chords.h"

namespace symremesh {

// Merges the corresponding clusters of the unpaired anchors of `points` (all anchors, before the
// chords are matched): chords whose ends lie at most `clusterLength` x the mean edge length apart
// (and at most 0.6 x the mean patch size), and whose arc is at most twice that, join a cluster;
// clusters correspond within `matchDistance` x the diagonal of the reflected centroid. Point
// indices are compacted. Returns the number of anchors merged into another.
int mergeAnchorClusters(const PatchMesh& mesh, const ChordSet& chords, MeshPoints& points,
                        double clusterLength, double matchDistance);

// True when a chord's two ends are different vertices of one (merged) point.
inline bool collapsedChord(const MeshPoints& points, const Chord& chord) {
  return chord.path.front() != chord.path.back() &&
         points.pointOfVertex[chord.path.front()] == points.pointOfVertex[chord.path.back()];
}

}  // namespace symremesh
