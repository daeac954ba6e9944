#pragma once

// An allocator for large arrays: on Linux it asks for transparent huge pages over the whole
// room, from its first byte. Read at random (the walk layout), a walk over a 2M-triangle mesh
// needs a few dozen TLB entries where 4 KiB pages needed one per face visited (a page walk each
// on top of the cache miss); written once (coverage's per-face temporaries), fresh memory takes
// one page fault per 2 MiB instead of 512 (large_buffer.h's helpers can only advise the whole
// huge pages inside a std::vector's room, often half of it).

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace geocover::geometry {

template <class T> struct HugePageAllocator {
    using value_type = T;

    HugePageAllocator() = default;
    template <class U> HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(std::size_t n) {
        constexpr std::size_t kHugePage = std::size_t{2} << 20;
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) // small meshes: plain pages, no 2 MiB of slack
            return static_cast<T*>(::operator new (bytes, std::align_val_t{alignof(T)}));
        const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
        void* p = std::aligned_alloc(kHugePage, rounded);
        if (!p)
            throw std::bad_alloc();
#ifdef __linux__
        madvise(p, rounded, MADV_HUGEPAGE); // a hint: without it the pages are just small
#endif
        return static_cast<T*>(p);
    }

    void deallocate(T* p, std::size_t n) {
        if (n * sizeof(T) < (std::size_t{2} << 20))
            ::operator delete (p, std::align_val_t{alignof(T)});
        else
            std::free(p);
    }

    /// Default-initialises (no zeroing of records the builder writes whole: one pass over
    /// 256 MB fewer at 2M faces).
    template <class U> void construct(U* p) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args> void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template <class U> bool operator==(const HugePageAllocator<U>&) const {
        return true;
    }
};

/// A std::vector on huge pages. Mind construct(): resize(n) leaves the new entries
/// default-initialised (indeterminate for numbers); assign(n, value) to set them.
template <class T> using LargeVector = std::vector<T, HugePageAllocator<T>>;

} // namespace geocover::geometry
