// The one parallel helper (STYLE.md §7): runs serially below a size threshold, with TBB above it.
// Work is split into chunks whose boundaries depend only on the size and the grain, never on the
// thread count, and reductions combine the chunks in order: the results are bit-identical for any
// number of threads.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace symremesh {

// Calls body(begin, end) on disjoint chunks covering [0, n), possibly concurrently.
void parallelForChunks(std::size_t n, std::size_t grain,
                       const std::function<void(std::size_t, std::size_t)>& body);

// Calls f(i) for every i in [0, n), possibly concurrently.
template <class F>
void parallelFor(std::size_t n, F&& f, std::size_t grain = 1024) {
  parallelForChunks(n, grain, [&f](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) f(i);
  });
}

// Sum of f(i) over [0, n) computed chunk by chunk in parallel, combined in chunk order, so the
// result does not depend on the thread count. T needs T{} as zero and operator+=.
template <class T, class F>
T parallelSum(std::size_t n, F&& f, std::size_t grain = 4096) {
  if (n == 0) return T{};
  const std::size_t chunks = (n + grain - 1) / grain;
  std::vector<T> partial(chunks, T{});
  parallelForChunks(chunks, 1, [&](std::size_t cb, std::size_t ce) {
    for (std::size_t c = cb; c < ce; ++c) {
      T acc{};
      const std::size_t end = (c + 1) * grain < n ? (c + 1) * grain : n;
      for (std::size_t i = c * grain; i < end; ++i) acc += f(i);
      partial[c] = acc;
    }
  });
  T total{};
  for (const T& p : partial) total += p;
  return total;
}

// Limits the worker threads for its lifetime (0 = all hardware threads).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Number of hardware threads TBB would use.
int hardwareThreads();

}  // namespace symremesh
