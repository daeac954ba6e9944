#pragma once

// An allocator for large arrays: on Linux it asks for transparent huge pages over the whole
// room, from its first byte. Read at random (the walk layout), a walk over a 2M-triangle mesh
// needs a few dozen TLB entries where 4 KiB pages needed one per face visited (a page walk each
// on top of the cache miss); written once (coverage's per-face temporaries), fresh memory takes
// one page fault per 2 MiB instead of 512 (large_buffer.h's helpers can only advise the whole
// huge pages inside a std::vector's room, often half of it).

#include <cstddef>
#include <new>
#include <utility>
#include <vector>

namespace geocover::geometry {

namespace detail {
/// Room of `bytes` (a whole number of 2 MiB pages) aligned to 2 MiB and advised onto huge pages;
/// with `reuse`, a block of the same size given back by releaseHugeRoom if one is kept.
void* takeHugeRoom(std::size_t bytes, bool reuse);
/// Frees room from takeHugeRoom; with `reuse`, keeps it for the next request of its size while
/// the kept blocks stay under a cap (kept room is neither zeroed again by the kernel nor faulted
/// in again: on this kind of virtual machine the first touch of fresh memory runs at 0.2-0.4
/// GB/s).
void releaseHugeRoom(void* room, std::size_t bytes, bool reuse);
} // namespace detail

/// With Reuse, freed room of up to kMaxKeptBlock is kept (at most kMaxKept in all) for the next
/// array of the same size: for temporaries remade at every call (coverage's), not for arrays
/// that live as long as a panel (the walk layout's), whose room is given back when freed.
template <class T, bool Reuse = false> struct HugePageAllocator {
    using value_type = T;
    template <class U> struct rebind { using other = HugePageAllocator<U, Reuse>; };

    HugePageAllocator() = default;
    template <class U> HugePageAllocator(const HugePageAllocator<U, Reuse>&) {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugePage) // small arrays: plain pages, no 2 MiB of slack
            return static_cast<T*>(::operator new (bytes, std::align_val_t{alignof(T)}));
        return static_cast<T*>(detail::takeHugeRoom(rounded(bytes), Reuse));
    }

    void deallocate(T* p, std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugePage)
            ::operator delete (p, std::align_val_t{alignof(T)});
        else
            detail::releaseHugeRoom(p, rounded(bytes), Reuse);
    }

    /// Default-initialises (no zeroing of records the builder writes whole: one pass over
    /// 256 MB fewer at 2M faces).
    template <class U> void construct(U* p) { ::new (static_cast<void*>(p)) U; }
    template <class U, class... Args> void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template <class U> bool operator==(const HugePageAllocator<U, Reuse>&) const { return true; }

private:
    static constexpr std::size_t kHugePage = std::size_t{2} << 20;
    static std::size_t rounded(std::size_t bytes) {
        return (bytes + kHugePage - 1) / kHugePage * kHugePage;
    }
};

/// A std::vector on huge pages whose room is reused from one call to the next (see
/// HugePageAllocator). Mind construct(): resize(n) leaves the new entries default-initialised
/// (indeterminate for numbers, and on reused room the last user's values); assign(n, value) to
/// set them.
template <class T> using LargeVector = std::vector<T, HugePageAllocator<T, true>>;

} // namespace geocover::geometry
