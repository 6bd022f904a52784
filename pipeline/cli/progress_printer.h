// Progress on stderr: one line redrawn in place on a terminal; on a pipe or file, a line when a
// stage ends ("lloyd done 0.51 s") and every 5 s of a long one (so logs stay short). Silent with
// --quiet.
#pragma once

#include "symremesh/core/progress.h"

#include <chrono>
#include <mutex>
#include <string>

namespace symremesh::cli {

class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet);
  ~ProgressPrinter();

  ProgressCallback callback();
  void message(const std::string& line);  // a full line (clears a pending redraw first)
  void finish();                          // ends a redrawn line

 private:
  void update(std::string_view stage, double fraction);
  void endStage(std::chrono::steady_clock::time_point now);  // plain mode: "STAGE done S s"

  bool quiet_;
  bool terminal_;
  bool pending_ = false;
  std::string stage_;
  std::chrono::steady_clock::time_point stageStart_;
  std::chrono::steady_clock::time_point lastDraw_;
  std::mutex mutex_;
};

}  // namespace symremesh::cli
