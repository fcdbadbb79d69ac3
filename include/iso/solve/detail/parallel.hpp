#pragma once
// Parallel loops over std::thread (no pool: one spawn per call), all deterministic:
// - parallel_for: static contiguous ranges, fixed for (n, threads);
// - parallel_for_weighted: static ranges of about equal summed cost, fixed for (costs, threads);
// - parallel_chunks: fixed chunks of `grain` items taken dynamically (atomic counter); the chunk
//   boundaries do not depend on the thread count, so per-chunk partials reduced in chunk order
//   give bit-identical results for every thread count.
#include <algorithm>
#include <atomic>
#include <cstddef>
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

/// As parallel_for, but the ranges have about equal cost: `prefix` has n + 1 entries, prefix[0] = 0,
/// prefix[i + 1] - prefix[i] = cost of item i (e.g. the Schur work of an eliminated block).
template <class F>
void parallel_for_weighted(int threads, const std::vector<long long>& prefix, F&& fn) {
  const int n = static_cast<int>(prefix.size()) - 1;
  threads = std::max(1, std::min(threads, n));
  if (threads <= 1) {
    fn(0, 0, std::max(n, 0));
    return;
  }
  std::vector<int> cut(static_cast<std::size_t>(threads) + 1, 0);
  cut[static_cast<std::size_t>(threads)] = n;
  for (int t = 1; t < threads; ++t) {
    const long long target = prefix[static_cast<std::size_t>(n)] / threads * t;
    const int c = static_cast<int>(std::lower_bound(prefix.begin(), prefix.end(), target) - prefix.begin());
    cut[static_cast<std::size_t>(t)] = std::clamp(c, cut[static_cast<std::size_t>(t) - 1], n);
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) {
    const int b = cut[static_cast<std::size_t>(t)], e = cut[static_cast<std::size_t>(t) + 1];
    pool.emplace_back([&fn, t, b, e] { fn(t, b, e); });
  }
  fn(0, cut[0], cut[1]);
  for (auto& th : pool) th.join();
}

/// Number of chunks parallel_chunks uses for n items.
inline int num_chunks(int n, int grain) { return n <= 0 ? 0 : (n + grain - 1) / grain; }

/// Calls fn(chunk, begin, end) for chunk c = [c grain, min(n, (c + 1) grain)), every chunk once;
/// `threads` workers take the next chunk from an atomic counter (dynamic load balance).
template <class F>
void parallel_chunks(int threads, int n, int grain, F&& fn) {
  grain = std::max(1, grain);
  const int nc = num_chunks(n, grain);
  threads = std::max(1, std::min(threads, nc));
  if (threads <= 1) {
    for (int c = 0; c < nc; ++c) fn(c, c * grain, std::min(n, (c + 1) * grain));
    return;
  }
  std::atomic<int> next{0};
  auto work = [&] {
    for (int c = next.fetch_add(1, std::memory_order_relaxed); c < nc; c = next.fetch_add(1, std::memory_order_relaxed))
      fn(c, c * grain, std::min(n, (c + 1) * grain));
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
}

}  // namespace iso::solve::detail
