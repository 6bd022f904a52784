#include "progress_printer.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace symremesh::cli {

namespace {
double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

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
    if (!terminal_) endStage(now);
    stage_ = std::string(stage);
    stageStart_ = now;
    lastDraw_ = now;
  }
  const int percent = static_cast<int>(100.0 * std::min(1.0, std::max(0.0, fraction)) + 0.5);
  if (terminal_) {
    if (!newStage && now - lastDraw_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
    std::fprintf(stderr, "\r\033[K%s %3d%%", stage_.c_str(), percent);
    std::fflush(stderr);
    pending_ = true;
  } else {
    // Plain lines: a stage that runs long says how far it is every 5 s.
    if (now - lastDraw_ < std::chrono::seconds(5)) return;
    std::fprintf(stderr, "%s %d %% after %.0f s\n", stage_.c_str(), percent, seconds(now - stageStart_));
  }
  lastDraw_ = now;
}

void ProgressPrinter::endStage(std::chrono::steady_clock::time_point now) {
  if (stage_.empty()) return;
  std::fprintf(stderr, "%s done %.2f s\n", stage_.c_str(), seconds(now - stageStart_));
  stage_.clear();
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
  if (!terminal_ && !quiet_) endStage(std::chrono::steady_clock::now());
  if (pending_) {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    pending_ = false;
  }
}

}  // namespace symremesh::cli
