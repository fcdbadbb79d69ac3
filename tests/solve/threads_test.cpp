// Threads (issue 5, "deterministic results for a fixed thread count"): LM with 2 or 3 threads agrees
// with 1 thread to rounding, and two runs with the same thread count give bit-identical parameters
// and costs. Also the loop primitives themselves (every item once, chunk boundaries independent
// of the thread count, balanced static ranges) and the huge-page buffers.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include "examples/solve/bal_problem.hpp"
#include "iso/solve.hpp"
#include "iso/solve/detail/buffer.hpp"
#include "iso/solve/detail/parallel.hpp"
#include "tests/support/data.hpp"

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
namespace iso_tests_solve_threads_test {

using namespace iso::solve;

namespace {

struct Run {
  Summary summary;
  std::vector<double> cameras, points;
};

Run run_lm(const iso_examples::BalData& data, int threads, int iterations) {
  Run r;
  iso_examples::BalData d = data;
  Problem p;
  REQUIRE(iso_examples::build_bal_problem(d, p).ok());
  SolverOptions o;
  o.max_iterations = iterations;
  o.num_threads = threads;
  o.function_tolerance = 0.0;  // always the same number of iterations
  r.summary = solve(p, LevenbergMarquardt<linear::SchurDense>{o});
  r.cameras = d.cameras;
  r.points = d.points;
  return r;
}

// max |a - b| / (1 + |a|) over both parameter arrays
double max_rel_diff(const Run& a, const Run& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.cameras.size(); ++i)
    m = std::max(m, std::abs(a.cameras[i] - b.cameras[i]) / (1 + std::abs(a.cameras[i])));
  for (std::size_t i = 0; i < a.points.size(); ++i)
    m = std::max(m, std::abs(a.points[i] - b.points[i]) / (1 + std::abs(a.points[i])));
  return m;
}

void check_threads(const iso_examples::BalData& d, int iterations) {
  const Run one = run_lm(d, 1, iterations), one_again = run_lm(d, 1, iterations);
  const Run two = run_lm(d, 2, iterations), two_again = run_lm(d, 2, iterations);
  const Run three = run_lm(d, 3, iterations);
  REQUIRE(one.summary.usable());
  REQUIRE(one.summary.iterations == iterations);
  CHECK(one.summary.final_cost < 0.5 * one.summary.initial_cost);  // the adjustment did something
  // fixed thread count: the same bits
  CHECK(one.cameras == one_again.cameras);
  CHECK(one.points == one_again.points);
  CHECK(one.summary.final_cost == one_again.summary.final_cost);
  CHECK(two.cameras == two_again.cameras);
  CHECK(two.points == two_again.points);
  CHECK(two.summary.final_cost == two_again.summary.final_cost);
  // other thread counts: the same result to rounding (the initial cost is summed in fixed chunks:
  // the same bits for every thread count)
  CHECK(two.summary.initial_cost == one.summary.initial_cost);
  CHECK(three.summary.initial_cost == one.summary.initial_cost);
  CHECK(two.summary.iterations == one.summary.iterations);
  CHECK(two.summary.final_cost == doctest::Approx(one.summary.final_cost).epsilon(1e-9));
  CHECK(three.summary.final_cost == doctest::Approx(one.summary.final_cost).epsilon(1e-9));
  CHECK(max_rel_diff(one, two) < 1e-7);
  CHECK(max_rel_diff(one, three) < 1e-7);
}

}  // namespace

TEST_CASE("LM threads: simulated BAL block, 2 and 3 threads equal 1 thread, repeated runs bit-identical") {
  // 12 cameras x 400 points = 4800 image points: several evaluation chunks and uneven Schur ranges
  check_threads(iso_examples::simulate_bal(12, 400, 3), 6);
}

TEST_CASE("LM threads: BAL ladybug-49, 2 and 3 threads equal 1 thread, repeated runs bit-identical") {
  auto d = iso_examples::read_bal(ISO_REQUIRE_DATA("bal/problem-49-7776-pre.txt"));
  REQUIRE(d.ok());
  check_threads(*d, 5);
}

TEST_CASE("parallel_chunks visits every item once in chunks that do not depend on the thread count") {
  const int n = 1003, grain = 64;
  CHECK(detail::num_chunks(n, grain) == 16);
  CHECK(detail::num_chunks(0, grain) == 0);
  for (int threads : {1, 2, 3, 7}) {
    std::vector<std::atomic<int>> seen(static_cast<std::size_t>(n));
    std::vector<int> lo(16, -1), hi(16, -1);
    detail::parallel_chunks(threads, n, grain, [&](int c, int b, int e) {
      lo[static_cast<std::size_t>(c)] = b;
      hi[static_cast<std::size_t>(c)] = e;
      for (int i = b; i < e; ++i) seen[static_cast<std::size_t>(i)].fetch_add(1);
    });
    for (int i = 0; i < n; ++i) CHECK(seen[static_cast<std::size_t>(i)].load() == 1);
    for (int c = 0; c < 16; ++c) {
      CHECK(lo[static_cast<std::size_t>(c)] == c * grain);
      CHECK(hi[static_cast<std::size_t>(c)] == std::min(n, (c + 1) * grain));
    }
  }
}

TEST_CASE("parallel_for_weighted splits into contiguous ranges of about equal cost") {
  // item i costs i (a skewed load): equal-count halves would give 1:3, equal-cost ranges ~1:1
  const int n = 1000;
  std::vector<long long> prefix(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) prefix[static_cast<std::size_t>(i) + 1] = prefix[static_cast<std::size_t>(i)] + i;
  std::vector<int> b2(2), e2(2);
  detail::parallel_for_weighted(2, prefix, [&](int t, int b, int e) {
    b2[static_cast<std::size_t>(t)] = b;
    e2[static_cast<std::size_t>(t)] = e;
  });
  CHECK(b2[0] == 0);
  CHECK(e2[0] == b2[1]);
  CHECK(e2[1] == n);
  const double c0 = static_cast<double>(prefix[static_cast<std::size_t>(e2[0])]);
  const double c1 = static_cast<double>(prefix.back()) - c0;
  CHECK(c0 / c1 == doctest::Approx(1.0).epsilon(0.01));
  // the first range ends at the smallest k with cost(0..k-1) = k(k-1)/2 >= half the total,
  // n(n-1)/4 = 249750: 707·706/2 = 249571 < 249750 <= 708·707/2 = 250278
  CHECK(e2[0] == 708);
  int calls = 0;
  detail::parallel_for_weighted(4, std::vector<long long>{0}, [&](int, int b, int e) {
    ++calls;
    CHECK(b == e);
  });
  CHECK(calls == 1);
}

TEST_CASE("parallel loops share the worker pool: loops from several user threads and nested loops all complete") {
  // one loop holds the pool at a time; concurrent and nested loops use their own threads (no
  // deadlock, every item once, the same sums as serial)
  const int n = 5000, grain = 97;
  long long expect = 0;
  for (int i = 0; i < n; ++i) expect += static_cast<long long>(i) * i;
  std::vector<long long> got(4 * 25, -1);
  std::vector<std::thread> users;
  for (int u = 0; u < 4; ++u)
    users.emplace_back([&, u] {
      for (int rep = 0; rep < 25; ++rep) {
        const int threads = 2 + (u + rep) % 3;
        std::vector<long long> part(static_cast<std::size_t>(detail::num_chunks(n, grain)), 0);
        detail::parallel_chunks(threads, n, grain, [&](int c, int b, int e) {
          long long s = 0;
          for (int i = b; i < e; ++i) s += static_cast<long long>(i) * i;
          part[static_cast<std::size_t>(c)] = s;
        });
        std::vector<long long> per(static_cast<std::size_t>(threads), 0);
        detail::parallel_for(threads, n, [&](int t, int b, int e) {
          // nested: a loop inside a loop body
          std::vector<long long> inner(2, 0);
          detail::parallel_for(2, e - b, [&](int ti, int ib, int ie) {
            for (int i = b + ib; i < b + ie; ++i) inner[static_cast<std::size_t>(ti)] += static_cast<long long>(i) * i;
          });
          per[static_cast<std::size_t>(t)] = inner[0] + inner[1];
        });
        long long a = 0, c = 0;
        for (long long x : part) a += x;
        for (long long x : per) c += x;
        got[static_cast<std::size_t>(u * 25 + rep)] = a == c ? a : -2;
      }
    });
  for (auto& th : users) th.join();
  for (long long g : got) CHECK(g == expect);
}

TEST_CASE("huge-page buffers hold their values and large ones are 2 MiB aligned") {
  detail::BigVector<double> big(3u << 18, 1.5);  // 6 MiB
  detail::BigVector<double> small(1000, 2.5);
  for (std::size_t i = 0; i < big.size(); i += 4096) big[i] = static_cast<double>(i);
  CHECK(big[4096] == 4096.0);
  CHECK(big[1] == 1.5);
  CHECK(small[999] == 2.5);
#if defined(__linux__)
  CHECK(reinterpret_cast<std::uintptr_t>(big.data()) % (std::uintptr_t{2} << 20) == 0);
#endif
  big.resize(10);  // shrink keeps the storage; the copy below is a small allocation
  detail::BigVector<double> copy = big;
  CHECK(copy.size() == 10);
  CHECK(copy[0] == 0.0);
}
}  // namespace iso_tests_solve_threads_test
