// The embedded default model: a procedural, raw-scan-like, approximately symmetric mask (a face
// with nose, brows, eye sockets, mouth and chin on an ellipsoidal shell), mirror-symmetric about
// x = 0 up to scan noise, an irregular (jittered, so asymmetric) tessellation, a few holes and one
// asymmetric detail: a gash on the right side of the chin, as in the paper's Figure 5.
#pragma once

#include "symremesh/core/types.h"

#include <array>
#include <cstdint>
#include <vector>

namespace symremesh {

struct DemoModelOptions {
  int faces = 50000;           // approximate face count (1,000 ... 2,000,000)
  double noise = 0.0003;       // normal noise, standard deviation as a fraction of the diagonal
  double jitter = 0.3;         // tessellation jitter, fraction of a grid step (breaks symmetry of
                               // the triangles, not of the shape)
  bool holes = true;           // cut three small holes (scanner occlusions)
  bool gash = true;            // the asymmetric chin gash
  std::uint64_t seed = 7;
  void validate() const;       // throws UsageError
};

IndexedMesh makeDemoMask(const DemoModelOptions& options = {});

// A painted look for the mask, one sRGB colour per vertex as a smooth function of position,
// mirror-symmetric about x = 0: bronze, darker towards the rim, with red lips and blue eye shadow
// (what `symremesh generate mask` writes, so the attribute transfer shows in `make demo`).
std::vector<std::array<std::uint8_t, 3>> demoMaskColors(const IndexedMesh& mask);

}  // namespace symremesh
