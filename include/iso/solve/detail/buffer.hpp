#pragma once
// Large engine buffers (Jacobian values, residuals, the dense reduced system, per-thread
// accumulators) on 2 MiB-aligned anonymous memory advised for transparent huge pages (Linux).
// Reason, measured on the 2-core VM: the first touch of a fresh 6 MB buffer costs ~1500 page
// faults, 20-35 ms (more than a whole BAL iteration); with MADV_HUGEPAGE it costs < 1 ms.
// Buffers below kHugeThreshold bytes and other systems use ::operator new.
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace iso::solve::detail {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  static constexpr std::size_t kHugeThreshold = std::size_t{256} << 10;

  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= kHugeThreshold) {
      const std::size_t len = round_up(bytes);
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
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= kHugeThreshold) {
      ::munmap(p, round_up(n * sizeof(T)));
      return;
    }
#endif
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
