// The library never prints: long stages report through this callback, which the CLI owns.
#pragma once

#include <functional>
#include <string_view>

namespace symremesh {

// stage: a short stable name ("voxelise", "lloyd 3/30"); fraction in [0, 1] of that stage.
using ProgressCallback = std::function<void(std::string_view stage, double fraction)>;

inline void reportProgress(const ProgressCallback& cb, std::string_view stage, double fraction) {
  if (cb) cb(stage, fraction);
}

}  // namespace symremesh

#include <string>
#include <vector>

namespace symremesh {

// Wall-clock seconds spent in one named stage; results carry a list of these for the reports.
struct StageTiming {
  std::string stage;
  double seconds = 0.0;
};

}  // namespace symremesh
