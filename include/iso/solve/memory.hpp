#pragma once
/// \file
/// Memory of the engine's large buffers. The Jacobian, the reduced system, its factor and inverse
/// and the per-thread accumulators live on 2 MiB-aligned anonymous mappings (transparent huge
/// pages); freed ones are kept in a bounded process-wide cache and reused by later solves and
/// covariance calls of similar size, which saves the kernel's zeroing of fresh pages (about 15 %
/// of a whole aerial adjustment with sigmas). Default limit 512 MiB of cached (freed, still
/// resident) memory; the oldest cached mappings are unmapped first to stay under it. Thread-safe.
/// Only on Linux (elsewhere the buffers come from operator new and these functions do nothing).
///
/// `LargeVector<T>` is a std::vector on the same memory: buffers of 64 KiB to 1 MiB are cut from
/// shared 2 MiB slabs, larger ones are mappings of their own (from the cache when it holds one of
/// the size), smaller ones come from operator new (aligned for over-aligned T). The Problem's
/// residual storage uses it. Why: on the 2-core VM
/// of the benchmarks every fresh 4 KiB page costs ~14 µs at its first touch (64 MB: 227 ms,
/// against 5-110 ms on huge pages), and building the FW1 problem touched ~60 MB of them.

#include <cstddef>
#include <vector>

#include "iso/solve/detail/buffer.hpp"

namespace iso::solve {

/// std::vector on the engine's huge-page buffers (see above); same interface as std::vector<T>.
template <class T>
using LargeVector = std::vector<T, detail::HugePageAllocator<T>>;

/// Bytes of freed buffers the cache may keep (0: no cache; the cached mappings over the new
/// limit, all for 0, are unmapped at once).
inline void set_buffer_cache_limit(std::size_t bytes) { detail::HugePageCache::instance().set_limit(bytes); }
/// The current limit (default 512 MiB).
inline std::size_t buffer_cache_limit() { return detail::HugePageCache::instance().limit(); }
/// Unmap every cached buffer (e.g. after the last adjustment of a long-running program); the
/// limit stays.
inline void release_buffer_cache() { detail::HugePageCache::instance().release(); }
/// Bytes currently held by the cache (freed buffers kept for reuse).
inline std::size_t buffer_cache_bytes() { return detail::HugePageCache::instance().bytes(); }

}  // namespace iso::solve
