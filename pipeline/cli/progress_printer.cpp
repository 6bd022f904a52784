#include "progress_printer.h"

#include <unistd.h>

#include <cstdio>

namespace symremesh::cli {

ProgressPrinter::ProgressPrinter(bool quiet) : quiet_(quiet), terminal_(::isatty(2) != 0) {}

ProgressPrinter::~ProgressPrinter() { finish(); }

ProgressCallback ProgressPrinter::callback() {
  if (quiet_) return {};
  return [this](std::string_view stage, double fraction) { update(stage, fraction); };
}

void ProgressPrinter::update(std::string_view stage, double fraction) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const bool newStage = stage != stage_;
  if (newStage) {
    stage_ = std::string(stage);
    stageStart_ = now;
  }
  const int percent = static_cast<int>(100.0 * std::min(1.0, std::max(0.0, fraction)) + 0.5);
  if (terminal_) {
    if (!newStage && now - lastDraw_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
    std::fprintf(stderr, "\r\033[K%s %3d%%", stage_.c_str(), percent);
    std::fflush(stderr);
    pending_ = true;
  } else {
    // Plain lines: at a stage's start, then at most every 5 s.
    if (!newStage && now - lastDraw_ < std::chrono::seconds(5)) return;
    std::fprintf(stderr, "%s %d%%\n", stage_.c_str(), percent);
  }
  lastDraw_ = now;
}

void ProgressPrinter::message(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_) {
    std::fputs("\r\033[K", stderr);
    pending_ = false;
  }
  std::fprintf(stderr, "%s\n", line.c_str());
}

void ProgressPrinter::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_) {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    pending_ = false;
  }
}

}  // namespace symremesh::cli
