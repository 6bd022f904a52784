// remesh: the symmetric VSA partition followed by the symmetric meshing, in one call.
#pragma once

#include "symremesh/core/progress.h"
#include "symremesh/remesh/meshing.h"
#include "symremesh/remesh/mirror_blend.h"
#include "symremesh/remesh/vsa_partition.h"

#include <string>

namespace symremesh {

// How far the output moves towards the mirror-symmetric surface of the first plane (the midway
// surface between the input and its reflection). At 1 the parts of the input that the plane
// supports are made exact mirror images (their mirror halves one triangulation, mirror_halves.h),
// so the output's vertices there come in exact mirror pairs.
struct SymmetryOptions {
  enum class Mode {
    kAuto,    // 1 where the first plane supports at least autoSupport of the surface, else off
    kOff,     // no plane: plain VSA and plain collapses
    kAmount,  // `amount` for the first plane
  };
  Mode mode = Mode::kAuto;
  double amount = 1.0;         // kAmount: in [0, 1]; 0 = the planes pair only what is already exact
  double autoSupport = 0.6;    // kAuto: fraction of the surface area the plane maps onto itself
                               // (bunny 0.46, fandisk 0.31; Igea 0.66, face.obj 1.0)
  double cutoff = 0.05;        // x diagonal: vertices whose reflection lies farther from the
                               // surface have no partner there and stay (mirror_blend.h)
  double pairTolerance = 0.01; // at amount 1: the mirror halves' tolerance (x diagonal) ...
  double pairCoverage = 0.9;   // ... and the fraction of a component that must lie within it

  void validate() const;  // throws UsageError
};

// What the symmetry options came to for a run.
struct SymmetryDecision {
  double amount = 0.0;      // towards the midway surface of the first plane
  bool planesUsed = false;  // false: plain
  std::string reason;       // one line: why (auto's choice)
};

struct RemeshOptions {
  SymmetryOptions symmetry;
  PartitionOptions partition;
  MeshingOptions meshing;
  void validate() const {
    symmetry.validate();
    partition.validate();
    meshing.validate();
  }
};

struct RemeshResult {
  SurfaceMesh mesh;              // the simplified mesh: 2-manifold, oriented
  PartitionResult partition;
  MeshingReport meshing;
  SymmetryDecision symmetry;
  MirrorBlendReport blend;                      // what the move towards the midway surface did
  std::vector<int> faceProxy;                   // per face of `mesh` (MeshingResult)
  std::vector<std::uint32_t> facePairedPlanes;  // per face of `mesh` (MeshingResult)
  std::vector<StageTiming> timings;  // partition stages then meshing stages
};

// The symmetry options applied to `planes` (strongest first).
SymmetryDecision decideSymmetry(const std::vector<SymmetryPlane>& planes, const SymmetryOptions& options);

// The most faces that may meet at one point of a remeshed surface. Every closest-point query near
// such a point visits all their boxes (a fan's slivers overlap), so the stages that query the
// surface grow with its square; no shared mesh comes near (168 is the largest).
constexpr long kMaxFacesAtOnePoint = 1024;

// Throws InputError naming the point when more than kMaxFacesAtOnePoint faces meet at it
// (counted by position, so copies of a split vertex count together).
void checkFacesAtOnePoint(const SurfaceMesh& mesh);

// Throws InputError from checkFacesAtOnePoint, UsageError from options.validate().
RemeshResult remeshSurface(const SurfaceMesh& mesh, const std::vector<SymmetryPlane>& planes,
                           const RemeshOptions& options, const ProgressCallback& progress = {});

}  // namespace symremesh
