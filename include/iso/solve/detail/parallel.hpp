#pragma once
// Deterministic static-partition parallel loop over std::thread (no pool: one spawn per call).
#include <algorithm>
#include <thread>
#include <utility>
#include <vector>

namespace iso::solve::detail {

/// Calls fn(thread_index, begin, end) on `threads` contiguous chunks of [0, n); chunk t always gets
/// the same range for fixed (n, threads), so reductions in thread order are deterministic.
template <class F>
void parallel_for(int threads, int n, F&& fn) {
  threads = std::max(1, std::min(threads, n));
  if (threads <= 1) {
    fn(0, 0, n);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads - 1));
  auto range = [&](int t) { return std::pair<int, int>(static_cast<int>(static_cast<long long>(n) * t / threads),
                                                       static_cast<int>(static_cast<long long>(n) * (t + 1) / threads)); };
  for (int t = 1; t < threads; ++t) {
    const auto r = range(t);
    pool.emplace_back([&fn, t, r] { fn(t, r.first, r.second); });
  }
  const auto r0 = range(0);
  fn(0, r0.first, r0.second);
  for (auto& th : pool) th.join();
}

}  // namespace iso::solve::detail
