#include "geometry/large_buffer.h"

#include "geometry/huge_page_allocator.h"

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace geocover::geometry {

void adviseHugePages(const void* data, std::size_t bytes) {
#ifdef __linux__
    constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
    if (data && last > first) // a hint: where it is refused, the pages are just small
        madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

namespace detail {
namespace {

// What the kept blocks may hold: all of coverage's temporaries at a few million samples (about
// 90 MB at 1M), bounded so that a closed panel's memory goes back to the system.
constexpr std::size_t kMaxKept = std::size_t{256} << 20;
constexpr std::size_t kMaxKeptBlock = std::size_t{128} << 20;

struct KeptRoom {
    std::mutex mutex;
    std::vector<std::pair<std::size_t, void*>> blocks; // (bytes, room)
    std::size_t bytes = 0;
};

KeptRoom& keptRoom() {
    static KeptRoom* kept = new KeptRoom; // never destroyed: blocks may be freed at exit
    return *kept;
}

} // namespace

void* takeHugeRoom(std::size_t bytes, bool reuse) {
    if (reuse) {
        KeptRoom& kept = keptRoom();
        const std::lock_guard lock(kept.mutex);
        for (std::size_t k = kept.blocks.size(); k-- > 0;)
            if (kept.blocks[k].first == bytes) {
                void* room = kept.blocks[k].second;
                kept.blocks.erase(kept.blocks.begin() + static_cast<std::ptrdiff_t>(k));
                kept.bytes -= bytes;
                return room;
            }
    }
    void* room = std::aligned_alloc(std::size_t{2} << 20, bytes);
    if (!room)
        throw std::bad_alloc();
    adviseHugePages(room, bytes);
    return room;
}

void releaseHugeRoom(void* room, std::size_t bytes, bool reuse) {
    if (reuse && bytes <= kMaxKeptBlock) {
        KeptRoom& kept = keptRoom();
        std::vector<void*> evicted; // the oldest blocks, to keep the latest sizes under the cap
        {
            const std::lock_guard lock(kept.mutex);
            while (kept.bytes + bytes > kMaxKept) {
                evicted.push_back(kept.blocks.front().second);
                kept.bytes -= kept.blocks.front().first;
                kept.blocks.erase(kept.blocks.begin());
            }
            kept.blocks.emplace_back(bytes, room);
            kept.bytes += bytes;
        }
        for (void* old : evicted)
            std::free(old);
        return;
    }
    std::free(room);
}

} // namespace detail

} // namespace geocover::geometry
