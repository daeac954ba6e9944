#pragma once

// Arrays of a million elements and more (a large panel's positions, triangles, connectivity and
// the temporaries that build them) on transparent huge pages. Memory fresh from the kernel costs
// a page fault per 4 KiB page on first write; on a virtual machine a fault costs microseconds,
// and opening a 5M-triangle panel writes about a gigabyte of fresh memory: over a quarter of
// its CPU time went to faults. A 2 MiB page takes one fault for 512 small ones.

#include <cstddef>
#include <vector>

namespace geocover::geometry {

/// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes) with huge pages
/// (Linux, where transparent huge pages are enabled or "madvise"; elsewhere it does nothing).
/// Only the pages not yet written are affected: call it between allocation and first use.
void adviseHugePages(const void* data, std::size_t bytes);

/// v.reserve(n), the new room advised onto huge pages when it is large.
template <class T> void reserveLarge(std::vector<T>& v, std::size_t n) {
    if (n <= v.capacity())
        return;
    v.reserve(n);
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

/// v.assign(n, value) in fresh memory advised onto huge pages when it is large.
template <class T> void assignLarge(std::vector<T>& v, std::size_t n, const T& value) {
    if (n > v.capacity())
        std::vector<T>().swap(v); // no copy of the old contents into the new room
    reserveLarge(v, n);
    v.assign(n, value);
}

/// v.resize(n) (value-initialised) in fresh memory advised onto huge pages when it is large.
template <class T> void resizeLarge(std::vector<T>& v, std::size_t n) {
    if (n > v.capacity() && v.empty())
        std::vector<T>().swap(v);
    reserveLarge(v, n);
    v.resize(n);
}

} // namespace geocover::geometry
