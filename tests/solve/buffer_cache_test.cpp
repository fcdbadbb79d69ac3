// The cache of freed huge-page buffers (detail/buffer.hpp, iso/solve/memory.hpp): a freed large
// BigVector is reused by the next allocation of a size it covers (same address), the cached bytes
// never exceed the limit (oldest unmapped first; mincore reports an unmapped range as ENOMEM),
// limit 0 unmaps everything, and 4 threads allocating, filling, checking and freeing buffers of
// mixed sizes through a small cache never see another thread's values. Buffers of up to 1 MiB
// share 2 MiB slabs (cut in order, the current slab reused from its start when empty, an empty
// slab given to the cache). LargeVector aligns
// over-aligned elements (small buffers from operator new, large ones mapped) and rejects a size
// whose byte count overflows.
#include <doctest/doctest.h>

#include <atomic>
#include <new>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <utility>
#include <vector>

#include "iso/solve/detail/buffer.hpp"
#include "iso/solve/memory.hpp"
#if defined(__linux__)
#include <cerrno>
#include <sys/mman.h>
#include <unistd.h>
#endif

// This file's own namespace: the tests are compiled in unity batches (tests/CMakeLists.txt).
#ifdef ISO_SOLVE_ASAN
extern "C" int __asan_address_is_poisoned(void const volatile* addr);
#endif

namespace iso_tests_solve_buffer_cache_test {

using namespace iso::solve;
using Buf = detail::BigVector<double>;

namespace {
constexpr std::size_t kMiB = std::size_t{1} << 20;
constexpr std::size_t doubles(std::size_t mib) { return mib * kMiB / sizeof(double); }

#if defined(__linux__) && defined(MADV_HUGEPAGE)
constexpr bool kCached = true;
// true when [p, p + bytes) is mapped in this process
bool mapped(const void* p, std::size_t bytes) {
  const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  std::vector<unsigned char> v((bytes + page - 1) / page);
  errno = 0;
  const int r = ::mincore(const_cast<void*>(p), bytes, v.data());  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  return r == 0;
}
#else
constexpr bool kCached = false;
bool mapped(const void*, std::size_t) { return false; }
#endif

// restores the default limit and an empty cache around each test
struct Fresh {
  Fresh() {
    set_buffer_cache_limit(detail::HugePageCache::kDefaultLimit);
    release_buffer_cache();
  }
  ~Fresh() {
    set_buffer_cache_limit(detail::HugePageCache::kDefaultLimit);
    release_buffer_cache();
  }
};
}  // namespace

TEST_CASE("a freed huge-page buffer is reused by the next one of its size, zero-filled by the vector") {
  if (!kCached) return;
  const Fresh fresh;
  CHECK(buffer_cache_limit() == std::size_t{512} * kMiB);
  const double* addr = nullptr;
  {
    Buf a(doubles(4), 7.0);
    addr = a.data();
    CHECK(buffer_cache_bytes() == 0);
  }
  CHECK(buffer_cache_bytes() == 4 * kMiB);
  CHECK(mapped(addr, 4 * kMiB));  // kept, not unmapped
  Buf b(doubles(4) - 100, 0.0);  // rounds up to the same 4 MiB
  CHECK(b.data() == addr);
  CHECK(buffer_cache_bytes() == 0);
  bool zero = true;
  for (double x : b) zero = zero && x == 0.0;
  CHECK(zero);  // the old 7.0 overwritten by the vector's fill
  Buf small(1000, 1.0);  // below the threshold: operator new, no cache
  CHECK(buffer_cache_bytes() == 0);
}

TEST_CASE("a cached buffer serves requests from 2/3 of its size up, its tail unmapped") {
  if (!kCached) return;
  const Fresh fresh;
  const double* addr = nullptr;
  { Buf a(doubles(8)); addr = a.data(); }
  CHECK(buffer_cache_bytes() == 8 * kMiB);
  {
    Buf c(doubles(4));  // 8 MiB is more than 1.5 x 4 MiB: a fresh mapping
    CHECK(c.data() != addr);
    CHECK(buffer_cache_bytes() == 8 * kMiB);
  }
  CHECK(buffer_cache_bytes() == 12 * kMiB);
  release_buffer_cache();
  CHECK(buffer_cache_bytes() == 0);
  CHECK(!mapped(addr, 8 * kMiB));
  { Buf a(doubles(8)); addr = a.data(); }
  {
    Buf d(doubles(6));  // 8 <= 1.5 x 6: reused, its last 2 MiB unmapped
    CHECK(d.data() == addr);
    CHECK(buffer_cache_bytes() == 0);
    CHECK(mapped(addr, 6 * kMiB));
    CHECK(!mapped(reinterpret_cast<const char*>(addr) + 6 * kMiB, 2 * kMiB));
  }
  CHECK(buffer_cache_bytes() == 6 * kMiB);  // returned with its new length
}

TEST_CASE("the cache stays under its limit, unmapping the oldest buffers first") {
  if (!kCached) return;
  const Fresh fresh;
  set_buffer_cache_limit(10 * kMiB);
  CHECK(buffer_cache_limit() == 10 * kMiB);
  std::vector<const double*> addr;
  {
    std::vector<Buf> bufs;
    for (int i = 0; i < 3; ++i) {
      bufs.emplace_back(doubles(4), 1.0 + i);
      addr.push_back(bufs.back().data());
    }
  }  // freed in order 0, 1, 2: 0 is unmapped to make room for 2
  CHECK(buffer_cache_bytes() == 8 * kMiB);
  CHECK(!mapped(addr[0], 4 * kMiB));
  CHECK(mapped(addr[1], 4 * kMiB));
  CHECK(mapped(addr[2], 4 * kMiB));
  const double* big = nullptr;
  { Buf b(doubles(12)); big = b.data(); }  // larger than the limit: unmapped at once
  CHECK(buffer_cache_bytes() == 8 * kMiB);
  CHECK(!mapped(big, 12 * kMiB));
  set_buffer_cache_limit(5 * kMiB);  // lowering the limit unmaps the oldest
  CHECK(buffer_cache_bytes() == 4 * kMiB);
  CHECK(!mapped(addr[1], 4 * kMiB));
  CHECK(mapped(addr[2], 4 * kMiB));
}

TEST_CASE("limit 0 unmaps the cached buffers and every freed one") {
  if (!kCached) return;
  const Fresh fresh;
  const double* a0 = nullptr;
  { Buf a(doubles(4)); a0 = a.data(); }
  CHECK(mapped(a0, 4 * kMiB));
  set_buffer_cache_limit(0);
  CHECK(buffer_cache_bytes() == 0);
  CHECK(!mapped(a0, 4 * kMiB));
  const double* b0 = nullptr;
  { Buf b(doubles(4), 2.0); b0 = b.data(); CHECK(b[12345] == 2.0); }
  CHECK(buffer_cache_bytes() == 0);
  CHECK(!mapped(b0, 4 * kMiB));
}

TEST_CASE("buffers of up to 1 MiB are cut from shared 2 MiB slabs, a freed slab goes to the cache") {
  if (!kCached) return;
  const Fresh fresh;
  auto& cache = detail::HugePageCache::instance();
  const std::size_t slab0 = cache.slab_bytes();  // a current slab of an earlier test may be open
  const double *a0 = nullptr, *b0 = nullptr;
  {
    Buf a(doubles(1) / 4, 1.0);  // 256 KiB: 4 granules
    Buf b(doubles(1) / 2, 2.0);  // 512 KiB, cut right after a (or from a new slab when a ended one)
    a0 = a.data();
    b0 = b.data();
    if (b0 == a0 + doubles(1) / 4) {
      CHECK(reinterpret_cast<std::uintptr_t>(a0) % (64 * 1024) == 0);
    }
    CHECK(a.back() == 1.0);
    CHECK(b.front() == 2.0);
    CHECK(buffer_cache_bytes() == 0);
    CHECK(cache.slab_bytes() >= 2 * kMiB);
  }
  {
    // both freed: their slab is the current one and is cut again from its start
    Buf c(doubles(1) / 4, 3.0);
    CHECK(c.data() == a0);
  }
  release_buffer_cache();  // the empty current slab is unmapped too
  CHECK(cache.slab_bytes() <= slab0);
  CHECK(!mapped(a0, kMiB));
  {
    // 960 KiB each (with the redzone granule of an ASan build 1 MiB): two per slab, the third in a
    // second slab
    const std::size_t n = doubles(1) - doubles(1) / 16;
    const std::size_t len = detail::HugePageAllocator<double>::small_len(n * sizeof(double));
    REQUIRE(len != 0);
    std::vector<Buf> bufs;
    for (int i = 0; i < 3; ++i) bufs.emplace_back(n, 1.0 * i);
    CHECK(reinterpret_cast<const char*>(bufs[0].data()) + len == reinterpret_cast<const char*>(bufs[1].data()));
    const auto slab_of = [](const double* p) { return reinterpret_cast<std::uintptr_t>(p) >> 21; };  // 2 MiB
    CHECK(slab_of(bufs[1].data()) == slab_of(bufs[0].data()));
    CHECK(slab_of(bufs[2].data()) != slab_of(bufs[0].data()));
    const double* first = bufs[0].data();
    bufs.erase(bufs.begin(), bufs.begin() + 2);  // the first slab holds no buffer now
    CHECK(buffer_cache_bytes() == 2 * kMiB);
    CHECK(mapped(first, 2 * kMiB));
    Buf big(doubles(2), 4.0);  // a 2 MiB request takes that cached slab mapping
    CHECK(big.data() == first);
    CHECK(buffer_cache_bytes() == 0);
  }
}

TEST_CASE("buffers from 64 KiB on come from the slabs, smaller ones from operator new") {
  if (!kCached) return;
  const Fresh fresh;
  // glibc's malloc maps every block of 128 KiB or more on its own, in 4 KiB pages (one fault of
  // ~10 µs each on the benchmark VM): the per-residual arrays of a BAL problem are of this size
  static_assert(detail::HugePageAllocator<double>::kHugeThreshold == 64 * 1024);
  auto& cache = detail::HugePageCache::instance();
  const std::size_t slab0 = cache.slab_bytes();
  {
    Buf a(8192, 1.0);    // 64 KiB: one granule of a slab
    Buf b(20000, 2.0);   // 156 KiB: three granules
    CHECK(reinterpret_cast<std::uintptr_t>(a.data()) % (64 * 1024) == 0);
    CHECK(reinterpret_cast<std::uintptr_t>(b.data()) % (64 * 1024) == 0);
    CHECK(cache.slab_bytes() >= 2 * kMiB);
    CHECK(a.back() == 1.0);
    CHECK(b.back() == 2.0);
    const std::size_t slabs = cache.slab_bytes();
    Buf c(8191, 3.0);  // below 64 KiB: operator new, no slab
    CHECK(cache.slab_bytes() == slabs);
    CHECK(c.back() == 3.0);
  }
  release_buffer_cache();
  CHECK(cache.slab_bytes() <= slab0);
}

#ifdef ISO_SOLVE_ASAN
TEST_CASE("under AddressSanitizer only the cut part of a slab is addressable") {
  if (!kCached) return;
  const Fresh fresh;
  Buf a(8192, 1.0);  // 64 KiB of usable memory, then its redzone granule, then the uncut slab
  const char* end = reinterpret_cast<const char*>(a.data() + a.size());
  CHECK(__asan_address_is_poisoned(end - 1) == 0);
  CHECK(__asan_address_is_poisoned(end) != 0);                          // the redzone granule
  const std::uintptr_t slab = reinterpret_cast<std::uintptr_t>(a.data()) & ~static_cast<std::uintptr_t>(2 * kMiB - 1);
  CHECK(__asan_address_is_poisoned(reinterpret_cast<const void*>(slab + 2 * kMiB - 1)) != 0);  // not yet cut
}
#endif

TEST_CASE("4 threads allocating and freeing cached buffers see only their own values") {
  const Fresh fresh;
  set_buffer_cache_limit(24 * kMiB);  // smaller than the 4 threads' peak: reuse and eviction
  std::atomic<int> bad{0};
  std::vector<std::thread> th;
  for (int t = 0; t < 4; ++t)
    th.emplace_back([t, &bad]() {
      const std::size_t kib[] = {1024, 2048, 3072, 5120, 2048, 4096, 300, 700};  // slab buffers up to 1 MiB
      // every 512th value tag + i, the others tag - i
      const auto check = [](const Buf& b, double tag) {
        for (std::size_t i = 0; i < b.size(); ++i)
          if (b[i] != (i % 512 == 0 ? tag + static_cast<double>(i) : tag - static_cast<double>(i))) return false;
        return true;
      };
      std::vector<std::pair<Buf, double>> keep;  // some live across iterations
      for (int it = 0; it < 60; ++it) {
        const std::size_t n = kib[static_cast<std::size_t>(it + t) % 8] * 128 - static_cast<std::size_t>(it % 3) * 1000;
        const double tag = 1e7 * (t + 1) + 1e5 * it;
        Buf b(n);
        for (std::size_t i = 0; i < n; ++i) b[i] = tag - static_cast<double>(i);
        for (std::size_t i = 0; i < n; i += 512) b[i] = tag + static_cast<double>(i);
        std::this_thread::yield();
        if (!check(b, tag)) bad.fetch_add(1);
        if (it % 4 == 0) keep.emplace_back(std::move(b), tag);
        if (keep.size() > 3) keep.erase(keep.begin());
        for (const auto& k : keep)
          if (!check(k.first, k.second)) bad.fetch_add(1);
      }
    });
  for (auto& x : th) x.join();
  CHECK(bad.load() == 0);
  CHECK(buffer_cache_bytes() <= 24 * kMiB);
}

TEST_CASE("LargeVector holds over-aligned elements and refuses sizes beyond its reach") {
  struct alignas(64) Wide {
    double v[3];
  };
  for (const std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{5000}, std::size_t{100000}}) {  // operator new, a slab, a mapping
    CAPTURE(n);
    LargeVector<Wide> a(n);
    CHECK(reinterpret_cast<std::uintptr_t>(a.data()) % 64 == 0);
    a.back().v[2] = 1.5;
    CHECK(a.back().v[2] == 1.5);
  }
  detail::HugePageAllocator<double> alloc;
  CHECK_THROWS_AS(static_cast<void>(alloc.allocate(static_cast<std::size_t>(-1) / 4)), std::bad_array_new_length);
}

}  // namespace iso_tests_solve_buffer_cache_test
