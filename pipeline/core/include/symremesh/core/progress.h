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

#include <chrono>
#include <string>
#include <vector>

namespace symremesh {

// Wall-clock seconds spent in one named stage; results carry a list of these for the reports.
struct StageTiming {
  std::string stage;
  double seconds = 0.0;
};

// Seconds elapsed since `start` on the steady clock.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Appends one StageTiming per lap: the time since the previous lap (or the construction).
class StageClock {
 public:
  explicit StageClock(std::vector<StageTiming>& timings) : timings_(timings) {}
  void lap(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    timings_.push_back({stage, std::chrono::duration<double>(now - last_).count()});
    last_ = now;
  }

 private:
  std::vector<StageTiming>& timings_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace symremesh
