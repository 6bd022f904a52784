#include "symremesh/detect/grid_function.h"

#include "symremesh/core/errors.h"
#include "shapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace symremesh {
namespace {

GridFunction gridOf(const IndexedMesh& mesh, int n, std::size_t samples = 60000) {
  GridFunctionOptions o;
  o.gridSize = n;
  const SurfaceSamples s = sampleSurface(mesh, samples, 5);
  return computeGridFunction(s, Vec3::Zero(), 1.0, o);
}

TEST(GridFunction, NonNegativeAndConcentratedOnTheSurface) {
  const GridFunction f = gridOf(test::icosphere(3), 32);
  double onSurface = 0.0, total = 0.0;
  for (int k = 0; k < f.size; ++k) {
    for (int j = 0; j < f.size; ++j) {
      for (int i = 0; i < f.size; ++i) {
        const float v = f.values[(static_cast<std::size_t>(k) * f.size + j) * f.size + i];
        ASSERT_GE(v, 0.0f);
        const Vec3 g(i, j, k);
        const double r = (g - Vec3::Constant(f.gridCentre())).norm() / f.scale;  // input units
        total += v;
        if (std::abs(r - 1.0) * f.scale < 2.5 * f.sigmaVoxels) onSurface += v;
      }
    }
  }
  EXPECT_GT(onSurface / total, 0.9);
}

TEST(GridFunction, SupportStaysInsideTheGrid) {
  for (int n : {24, 32, 64}) {
    const GridFunction f = gridOf(test::icosphere(2), n, 5000);
    EXPECT_LE(f.radiusVoxels, f.gridCentre() - 1.0 + 1e-9) << n;
  }
  EXPECT_THROW(gridOf(test::icosphere(2), 16, 5000), UsageError);  // no room for a 3-sigma blur
}

TEST(GridFunction, DoesNotDependOnTheTessellation) {
  const GridFunction a = gridOf(test::icosphere(3), 32, 200000);
  const GridFunction b = gridOf(test::icosphere(5), 32, 200000);
  double diff = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    diff += (a.values[i] - b.values[i]) * (a.values[i] - b.values[i]);
    norm += a.values[i] * a.values[i];
  }
  EXPECT_LT(std::sqrt(diff / norm), 0.05);
}

TEST(GridFunction, ValidateRejectsBadOptions) {
  GridFunctionOptions o;
  o.gridSize = 4;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.sigmaVoxels = 0.0;
  EXPECT_THROW(o.validate(), UsageError);
  o = {};
  o.fillFraction = 0.6;
  EXPECT_THROW(o.validate(), UsageError);
}

}  // namespace
}  // namespace symremesh
