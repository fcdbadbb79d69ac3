#pragma once
// Large engine buffers (Jacobian values, residuals, the dense reduced system, per-thread
// accumulators) on 2 MiB-aligned anonymous memory advised for transparent huge pages (Linux).
// Reason, measured on the 2-core VM: the first touch of a fresh 6 MB buffer costs ~1500 page
// faults, 20-35 ms (more than a whole BAL iteration); with MADV_HUGEPAGE it costs < 1 ms.
// Buffers below kHugeThreshold (64 KiB) and other systems use ::operator new. Buffers of up to
// 1 MiB are cut from shared 2 MiB slabs (in 64 KiB granules) instead of a huge page each: measured
// on the same VM, a fresh huge page costs ~3.5 ms at its first touch (the host backs it), and the
// 30 index and n-vector arrays of a BAL problem of 300-900 KB each had taken 60 MB of huge pages.
// The threshold was 256 KiB: glibc's malloc maps every block of 128 KiB or more on its own, in
// 4 KiB pages, and the 124-248 KB per-residual arrays of BAL ladybug-49 cost ~900 of those faults
// (~10 µs each) in every solver set-up; on slabs the set-up took 9-11 ms instead of 17-33 ms.
//
// Freed mappings are kept for reuse in a bounded process-wide cache (HugePageCache) instead of
// being unmapped: even on huge pages the kernel zeroes every fresh page at its first touch, and a
// whole FW1 adjustment with sigmas allocates the 64 MB dense reduced system (factorised in place),
// its per-thread accumulators and the inverse again in every solve and covariance call (~15 % of its
// samples were page faults, clear_page). A cached mapping is reused by an allocation whose
// rounded length it covers with at most 50 % to spare (the spare tail is unmapped): a small
// request never consumes a large mapping that the next large one would have reused. The cache
// holds at most buffer_cache_limit() bytes, beyond it the oldest cached mappings are unmapped
// first. Default 512 MiB: S, one per-thread accumulator and the inverse of the largest reduced
// system the covariance path stores dense by default (n = 4000, twice dense_limit) are 3 x 128 MB,
// plus room for the Jacobian; the whole working set of FW1 (n = 2830, 2 threads) is then reused by
// the covariance after the solve and by every later adjustment of the same size (measured before
// the in-place factorisation: 454 fresh huge-page faults per adjustment with sigmas, 171 for the
// first and none for the next ones with the cache). Control it with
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
    const std::lock_guard<std::mutex> lock(m_);
    return take_locked(len);
  }

  /// Keep the mapping [p, p + len) for reuse, the oldest cached ones unmapped to stay under the
  /// limit; false (nothing kept) when the limit is below len: the caller unmaps it.
  bool give(void* p, std::size_t len) noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    return give_locked(p, len);
  }

  /// Bytes of the mapped 2 MiB slabs that hold small buffers (live or not yet given back).
  std::size_t slab_bytes() const noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    return slabs_.size() * kHugePage;
  }

  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  static constexpr std::size_t kGranule = std::size_t{64} << 10;  ///< unit of the slab buffers

 private:
  void* take_locked(std::size_t len) noexcept {
    std::size_t best = entries_.size();
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const std::size_t l = entries_[i].len;
      if (l >= len && l - len <= len / 2 && (best == entries_.size() || l < entries_[best].len)) best = i;
    }
    if (best == entries_.size()) return nullptr;
    const Entry got = entries_[best];
    entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(best));
    total_ -= got.len;
    unpoison(got.p, got.len);
    if (got.len > len) unmap(static_cast<char*>(got.p) + len, got.len - len);
    return got.p;
  }
  bool give_locked(void* p, std::size_t len) noexcept {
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

 public:
  /// A buffer of `len` bytes (a multiple of kGranule, at most kHugePage) cut from a shared 2 MiB
  /// slab, its first `usable` bytes addressable (the rest stays poisoned under AddressSanitizer);
  /// nullptr when no slab can be mapped. Buffers are cut one after the other from the current
  /// slab; a slab whose buffers are all freed goes back to the cache as one mapping (the current
  /// one is cut again from its start).
  void* take_small(std::size_t len, std::size_t usable) noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    if (cur_ == kNone || slabs_[cur_].used + len > kHugePage) {
      void* base = take_locked(kHugePage);
      if (base == nullptr) base = map_fresh(kHugePage);
      if (base == nullptr) return nullptr;
      poison(base, kHugePage);  // under AddressSanitizer only the cut buffers become addressable
      try {
        slabs_.push_back({reinterpret_cast<std::uintptr_t>(base), 0, 0});
      } catch (...) {
        if (!give_locked(base, kHugePage)) unmap(base, kHugePage);
        return nullptr;
      }
      cur_ = slabs_.size() - 1;
    }
    Slab& sl = slabs_[cur_];
    void* p = reinterpret_cast<void*>(sl.base + sl.used);
    sl.used += len;
    ++sl.live;
    poison(p, len);
    unpoison(p, usable);
    return p;
  }
  /// Return a buffer of take_small (same len).
  void give_small(void* p, std::size_t len) noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    const std::uintptr_t base = reinterpret_cast<std::uintptr_t>(p) & ~static_cast<std::uintptr_t>(kHugePage - 1);
    poison(p, len);
    for (std::size_t i = 0; i < slabs_.size(); ++i) {
      if (slabs_[i].base != base) continue;
      if (--slabs_[i].live > 0) return;
      if (i == cur_) {
        slabs_[i].used = 0;  // cut again from its start
        return;
      }
      slabs_.erase(slabs_.begin() + static_cast<std::ptrdiff_t>(i));
      if (cur_ != kNone && cur_ > i) --cur_;
      if (!give_locked(reinterpret_cast<void*>(base), kHugePage)) unmap(reinterpret_cast<void*>(base), kHugePage);
      return;
    }
  }

  /// A fresh 2 MiB-aligned mapping of `len` bytes (a kHugePage multiple) advised for huge pages;
  /// nullptr when the system refuses it.
  static void* map_fresh(std::size_t len) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    void* p = ::mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return nullptr;
    const auto base = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = (base + kHugePage - 1) & ~static_cast<std::uintptr_t>(kHugePage - 1);
    if (aligned > base) ::munmap(p, aligned - base);
    const std::uintptr_t tail = aligned + len, end = base + len + kHugePage;
    if (end > tail) ::munmap(reinterpret_cast<void*>(tail), end - tail);
    ::madvise(reinterpret_cast<void*>(aligned), len, MADV_HUGEPAGE);  // advice only: failure is harmless
    return reinterpret_cast<void*>(aligned);
#else
    static_cast<void>(len);
    return nullptr;
#endif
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
    if (cur_ != kNone && slabs_[cur_].live == 0) {  // the current slab, when it holds no buffer
      unmap(reinterpret_cast<void*>(slabs_[cur_].base), kHugePage);
      slabs_.erase(slabs_.begin() + static_cast<std::ptrdiff_t>(cur_));
      cur_ = kNone;
    }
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
  struct Slab {
    std::uintptr_t base;
    std::size_t used;  // bytes cut from its start
    int live;          // buffers not yet given back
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
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<Slab> slabs_;  // with live buffers, and the current one
  std::size_t cur_ = kNone;  // index of the slab new small buffers are cut from
};

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = HugePageCache::kHugePage;
  static constexpr std::size_t kHugeThreshold = std::size_t{64} << 10;

  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= kHugeThreshold) {
      HugePageCache& cache = HugePageCache::instance();
      if (const std::size_t len = small_len(bytes); len != 0) {
        if (void* p = cache.take_small(len, bytes)) return static_cast<T*>(p);
        throw std::bad_alloc();
      }
      const std::size_t len = round_up(bytes);
      if (void* c = cache.take(len)) return static_cast<T*>(c);
      if (void* p = HugePageCache::map_fresh(len)) return static_cast<T*>(p);
      throw std::bad_alloc();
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
      HugePageCache& cache = HugePageCache::instance();
      if (const std::size_t len = small_len(n * sizeof(T)); len != 0) {
        cache.give_small(p, len);
        return;
      }
      const std::size_t len = round_up(n * sizeof(T));
      if (!cache.give(p, len)) HugePageCache::unmap(p, len);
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
  /// Slab length of a buffer of `bytes` (granule multiple; under AddressSanitizer one more
  /// granule, a poisoned redzone before the next buffer), 0 when it gets mappings of its own.
  static std::size_t small_len(std::size_t bytes) {
    constexpr std::size_t g = HugePageCache::kGranule;
#ifdef ISO_SOLVE_ASAN
    const std::size_t len = (bytes + g - 1) / g * g + g;
#else
    const std::size_t len = (bytes + g - 1) / g * g;
#endif
    return len <= kHugePage / 2 ? len : 0;
  }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept { return false; }
};

/// std::vector on huge-page memory (see above); same interface as std::vector<T>.
template <class T>
using BigVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace iso::solve::detail
