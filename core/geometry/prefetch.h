#pragma once

// A software prefetch that the compiler keeps, for the loops that hide memory latency by asking
// for a line ahead of its use (the geodesic walk, coverage's candidate scan, the binary STL
// reader's weld table).

namespace geocover::geometry {

/// A hint to load the cache line at p into all cache levels; never faults, changes no result.
/// On x86 an asm statement: GCC 12 takes a function that only prefetches for one without side
/// effects and deletes its calls (__builtin_prefetch and _mm_prefetch both vanished from the
/// walk, and the STL reader's prefetches were never issued).
inline void prefetchLine(const void* p) {
#if defined(__x86_64__) || defined(__i386__)
    asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(p)));
#elif defined(__GNUC__)
    __builtin_prefetch(p);
#else
    (void)p;
#endif
}

} // namespace geocover::geometry
