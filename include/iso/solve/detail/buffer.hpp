#pragma once
// Large engine buffers (Jacobian values, residuals, the dense reduced system, per-thread
// accumulators) on 2 MiB-aligned anonymous memory advised for transparent huge pages (Linux).
// Reason, measured on the 2-core VM: the first touch of a fresh 6 MB buffer costs ~1500 page
// faults, 20-35 ms (more than a whole BAL iteration); with MADV_HUGEPAGE it costs < 1 ms.
// Buffers below kHugeThreshold bytes and other systems use ::operator new.
//
// Freed mappings are kept for reuse in a bounded process-wide cache (HugePageCache) instead of
// being unmapped: even on huge pages the kernel zeroes every fresh page at its first touch, and a
// whole FW1 adjustment with sigmas allocates the 64 MB dense reduced system, its per-thread
// accumulators and the factor again in every solve and covariance call (~15 % of its
// samples were page faults, clear_page). A cached mapping is reused by an allocation whose
// rounded length it covers with at most 50 % to spare (the spare tail is unmapped): a small
// request never consumes a large mapping that the next large one would have reused. The cache
// holds at most buffer_cache_limit() bytes, beyond it the oldest cached mappings are unmapped
// first. Default 512 MiB: S, one per-thread accumulator and the dense factor of the largest
// reduced system the covariance path stores dense by default (n = 4000, twice dense_limit) are
// 3 x 128 MB, plus room for the Jacobian; the whole working set of FW1 (n = 2830, 2 threads, about
// 340 MiB) is then reused by the covariance after the solve and by every later adjustment of the
// same size (measured: 454 fresh huge-page faults per adjustment with sigmas, 171 for the first
// and none for the next ones with the cache). Control it with
// iso::solve::set_buffer_cache_limit (0 disables it and releases everything) and
// iso::solve::release_buffer_cache (iso/solve/memory.hpp). Thread-safe (one mutex; taken only for
// buffers of at least kHugeThreshold bytes). Cached memory stays mapped (and resident); under
// AddressSanitizer it is poisoned while cached, so a use after free is still reported, and
// unmapped memory is never handed out again. The contents of a reused buffer are unspecified
// until written; std::vector value-initialises or fills what it constructs, so results do not
// depend on the cache.
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <new>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

#if defined(__SANITIZE_ADDRESS__)
#define ISO_SOLVE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ISO_SOLVE_ASAN 1
#endif
#endif
#ifdef ISO_SOLVE_ASAN
// the sanitizer's own interface (sanitizer/asan_interface.h), declared here to keep the includes
// of module solve to the standard library and the system
extern "C" void __asan_poison_memory_region(void const volatile* addr, std::size_t size);
extern "C" void __asan_unpoison_memory_region(void const volatile* addr, std::size_t size);
#endif

namespace iso::solve::detail {

/// Freed huge-page mappings kept for reuse (see above). One per process, never destroyed (buffers
/// freed by static destructors after main still find it; the mappings go with the process).
class HugePageCache {
 public:
  static constexpr std::size_t kDefaultLimit = std::size_t{512} << 20;

  static HugePageCache& instance() {
    static HugePageCache* const cache = new HugePageCache;  // NOLINT(cppcoreguidelines-owning-memory)
    return *cache;
  }

  /// A cached mapping of `len` bytes (huge-page multiple), taken from the smallest cached one of
  /// len to 1.5 len bytes (its tail beyond len unmapped); nullptr when none fits.
  void* take(std::size_t len) noexcept {
    Entry got{nullptr, 0};
    {
      const std::lock_guard<std::mutex> lock(m_);
      std::size_t best = entries_.size();
      for (std::size_t i = 0; i < entries_.size(); ++i) {
        const std::size_t l = entries_[i].len;
        if (l >= len && l - len <= len / 2 && (best == entries_.size() || l < entries_[best].len)) best = i;
      }
      if (best == entries_.size()) return nullptr;
      got = entries_[best];
      entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(best));
      total_ -= got.len;
    }
    // ours alone from here
    unpoison(got.p, got.len);
    if (got.len > len) unmap(static_cast<char*>(got.p) + len, got.len - len);
    return got.p;
  }

  /// Keep the mapping [p, p + len) for reuse, the oldest cached ones unmapped to stay under the
  /// limit; false (nothing kept) when the limit is below len: the caller unmaps it.
  bool give(void* p, std::size_t len) noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    if (len > limit_) return false;
    std::size_t drop = 0, freed = 0;
    while (total_ - freed + len > limit_) freed += entries_[drop++].len;
    try {
      entries_.reserve(entries_.size() - drop + 1);
    } catch (...) {
      return false;
    }
    for (std::size_t i = 0; i < drop; ++i) unmap(entries_[i].p, entries_[i].len);
    entries_.erase(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(drop));
    total_ -= freed;
    poison(p, len);
    entries_.push_back({p, len});
    total_ += len;
    return true;
  }

  void set_limit(std::size_t bytes) noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    limit_ = bytes;
    std::size_t drop = 0, freed = 0;
    while (total_ - freed > limit_) freed += entries_[drop++].len;
    for (std::size_t i = 0; i < drop; ++i) unmap(entries_[i].p, entries_[i].len);
    entries_.erase(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(drop));
    total_ -= freed;
  }
  void release() noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    for (const Entry& e : entries_) unmap(e.p, e.len);
    entries_.clear();
    total_ = 0;
  }
  std::size_t limit() const noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    return limit_;
  }
  std::size_t bytes() const noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    return total_;
  }

  static void unmap(void* p, std::size_t len) noexcept {
#if defined(__linux__)
    unpoison(p, len);
    ::munmap(p, len);
#else
    static_cast<void>(p);
    static_cast<void>(len);
#endif
  }

 private:
  struct Entry {
    void* p;
    std::size_t len;
  };
  static void poison(void* p, std::size_t len) noexcept {
#ifdef ISO_SOLVE_ASAN
    __asan_poison_memory_region(p, len);
#else
    static_cast<void>(p);
    static_cast<void>(len);
#endif
  }
  static void unpoison(void* p, std::size_t len) noexcept {
#ifdef ISO_SOLVE_ASAN
    __asan_unpoison_memory_region(p, len);
#else
    static_cast<void>(p);
    static_cast<void>(len);
#endif
  }

  HugePageCache() = default;
  mutable std::mutex m_;
  std::vector<Entry> entries_;  // oldest first
  std::size_t total_ = 0, limit_ = kDefaultLimit;
};

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  static constexpr std::size_t kHugeThreshold = std::size_t{256} << 10;

  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= kHugeThreshold) {
      const std::size_t len = round_up(bytes);
      if (void* c = HugePageCache::instance().take(len)) return static_cast<T*>(c);
      void* p = ::mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      const auto base = reinterpret_cast<std::uintptr_t>(p);
      const std::uintptr_t aligned = (base + kHugePage - 1) & ~static_cast<std::uintptr_t>(kHugePage - 1);
      if (aligned > base) ::munmap(p, aligned - base);
      const std::uintptr_t tail = aligned + len, end = base + len + kHugePage;
      if (end > tail) ::munmap(reinterpret_cast<void*>(tail), end - tail);
      ::madvise(reinterpret_cast<void*>(aligned), len, MADV_HUGEPAGE);  // advice only: failure is harmless
      return reinterpret_cast<T*>(aligned);
    }
#endif
    if constexpr (alignof(T) > __STDCPP_DEFAULT_NEW_ALIGNMENT__)
      return static_cast<T*>(::operator new(bytes, std::align_val_t{alignof(T)}));
    else
      return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= kHugeThreshold) {
      const std::size_t len = round_up(n * sizeof(T));
      if (!HugePageCache::instance().give(p, len)) HugePageCache::unmap(p, len);
      return;
    }
#endif
    if constexpr (alignof(T) > __STDCPP_DEFAULT_NEW_ALIGNMENT__)
      ::operator delete(p, std::align_val_t{alignof(T)});
    else
      ::operator delete(p);
    static_cast<void>(n);
  }
  static std::size_t round_up(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept { return false; }
};

/// std::vector on huge-page memory (see above); same interface as std::vector<T>.
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace iso::solve::detail
