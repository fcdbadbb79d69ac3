#pragma once
// Parallel loops, all deterministic:
// - parallel_for: static contiguous ranges, fixed for (n, threads);
// - parallel_for_weighted: static ranges of about equal summed cost, fixed for (costs, threads);
// - parallel_chunks: fixed chunks of `grain` items taken dynamically (atomic counter); the chunk
//   boundaries do not depend on the thread count, so per-chunk partials reduced in chunk order
//   give bit-identical results for every thread count.
// The workers come from one process-wide pool (created on first use, grown on demand, joined at
// exit). One parallel loop holds the pool at a time: a loop started while the pool is busy (by
// another user thread, or nested inside a loop body) spawns its own std::threads instead, so
// concurrent solves never wait for each other and never deadlock.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace iso::solve::detail {

/// Persistent workers for the loops below. run(n, fn) calls fn(0) on the calling thread and
/// fn(1) ... fn(n - 1) on pool workers, and returns when all have returned.
template <class Lazy = void>
class ThreadPoolT {
 public:
  static ThreadPoolT& instance() {
    static ThreadPoolT pool;
    return pool;
  }
  ThreadPoolT(const ThreadPoolT&) = delete;
  ThreadPoolT& operator=(const ThreadPoolT&) = delete;
  ~ThreadPoolT() {
    {
      std::lock_guard<std::mutex> lk(m_);
      stop_ = true;
    }
    work_cv_.notify_all();
    for (auto& w : workers_) w.join();
  }

  template <class F>
  void run(int n, F& fn) {
    if (n <= 1) {
      fn(0);
      return;
    }
    // an atomic flag, not a mutex: a nested loop on the owning thread must see "busy" too
    bool expected = false;
    if (!busy_.compare_exchange_strong(expected, true, std::memory_order_acquire)) {
      // pool in use (another solve, or a nested loop): own threads
      std::vector<std::thread> own;
      own.reserve(static_cast<std::size_t>(n - 1));
      for (int t = 1; t < n; ++t) own.emplace_back([&fn, t] { fn(t); });
      run_and_join(fn, [&] {
        for (auto& th : own) th.join();
      });
      return;
    }
    struct Release {
      std::atomic<bool>& flag;
      ~Release() { flag.store(false, std::memory_order_release); }
    } release{busy_};
    auto call = [](void* f, int t) { (*static_cast<F*>(f))(t); };
    {
      std::lock_guard<std::mutex> lk(m_);
      while (static_cast<int>(workers_.size()) < n - 1) {
        const int id = static_cast<int>(workers_.size()) + 1;
        workers_.emplace_back([this, id] { worker(id); });
      }
      job_ = &fn;
      call_ = call;
      job_threads_ = n;
      pending_ = n - 1;
      ++generation_;
    }
    work_cv_.notify_all();
    run_and_join(fn, [&] {
      std::unique_lock<std::mutex> lk(m_);
      done_cv_.wait(lk, [&] { return pending_ == 0; });
      job_ = nullptr;
    });
  }

 private:
  ThreadPoolT() = default;

  // fn(0) here, then `join`, also when fn(0) throws (the workers refer to fn)
  template <class F, class J>
  static void run_and_join(F& fn, J&& join) {
    try {
      fn(0);
    } catch (...) {
      join();
      throw;
    }
    join();
  }

  void worker(int id) {
    unsigned long long seen = 0;
    std::unique_lock<std::mutex> lk(m_);
    for (;;) {
      work_cv_.wait(lk, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      if (id >= job_threads_) continue;
      void* job = job_;
      void (*call)(void*, int) = call_;
      lk.unlock();
      call(job, id);  // a throwing loop body terminates, as with a plain std::thread
      lk.lock();
      if (--pending_ == 0) done_cv_.notify_one();
    }
  }

  std::atomic<bool> busy_{false};  // set by the loop that uses the workers
  std::mutex m_;     // guards everything below
  std::condition_variable work_cv_, done_cv_;
  std::vector<std::thread> workers_;
  void* job_ = nullptr;
  void (*call_)(void*, int) = nullptr;
  int job_threads_ = 0, pending_ = 0;
  unsigned long long generation_ = 0;
  bool stop_ = false;
};

using ThreadPool = ThreadPoolT<>;

/// Calls fn(thread_index, begin, end) on `threads` contiguous chunks of [0, n); chunk t always gets
/// the same range for fixed (n, threads), so reductions in thread order are deterministic.
template <class F>
void parallel_for(int threads, int n, F&& fn) {
  threads = std::max(1, std::min(threads, n));
  if (threads <= 1) {
    fn(0, 0, n);
    return;
  }
  auto body = [&](int t) {
    fn(t, static_cast<int>(static_cast<long long>(n) * t / threads),
       static_cast<int>(static_cast<long long>(n) * (t + 1) / threads));
  };
  ThreadPool::instance().run(threads, body);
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
  auto body = [&](int t) { fn(t, cut[static_cast<std::size_t>(t)], cut[static_cast<std::size_t>(t) + 1]); };
  ThreadPool::instance().run(threads, body);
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
  auto body = [&](int) {
    for (int c = next.fetch_add(1, std::memory_order_relaxed); c < nc; c = next.fetch_add(1, std::memory_order_relaxed))
      fn(c, c * grain, std::min(n, (c + 1) * grain));
  };
  ThreadPool::instance().run(threads, body);
}

}  // namespace iso::solve::detail
