#include "file_access.h"
#include "float_corner_welder.h"
#include "geometry/large_buffer.h"
#include "stl_parts.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace geocover::io::detail {
namespace {

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kRecordBytes = 50;
/// Triangles read per block: 3.2 MB, large enough for full-speed reads, small enough to ignore.
constexpr std::size_t kBlockTriangles = 65536;

std::uint32_t loadU32(const char* bytes) {
    std::uint32_t value = 0;
    for (int i = 3; i >= 0; --i)
        value = (value << 8) | static_cast<unsigned char>(bytes[i]);
    return value;
}

/// The twelve little-endian floats of a record: normal, then three corners.
void loadFloats(const char* record, float (&values)[12]) {
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(values, record, sizeof values);
    } else {
        for (int i = 0; i < 12; ++i)
            values[i] = std::bit_cast<float>(loadU32(record + 4 * i));
    }
}

/// Triangles between a slot prefetch and its use: enough to cover a memory access.
constexpr std::size_t kPrefetchAhead = 8;

void prefetchCorners(const FloatCornerWelder& welder, const char* record) {
    float v[12];
    loadFloats(record, v);
    for (int i = 3; i < 12; i += 3)
        welder.prefetch(v[i], v[i + 1], v[i + 2]);
}

/// Checks the declared count against the size before anything is allocated from it.
std::size_t checkedCount(std::uint32_t declared, std::uint64_t size, std::string_view name,
                         std::vector<std::string>& warnings) {
    const std::uint64_t held = (size - kHeaderBytes) / kRecordBytes;
    if (declared > held) {
        fail(name, "binary STL declares " + std::to_string(declared) +
                       " triangles but holds only " + std::to_string(held) + " (file truncated?)");
    }
    if (declared == 0)
        fail(name, "no triangles found (the binary STL header declares 0)");
    const std::uint64_t trailing = size - kHeaderBytes - kRecordBytes * std::uint64_t{declared};
    if (trailing > 0)
        warnings.push_back(std::to_string(trailing) + " trailing bytes ignored");
    return declared;
}

} // namespace

geometry::TriangleMesh readBinaryStl(ByteSource& source, std::string_view name,
                                     std::vector<std::string>& warnings) {
    char header[kHeaderBytes];
    if (source.size() < kHeaderBytes || source.read(header, kHeaderBytes) != kHeaderBytes)
        fail(name, "binary STL shorter than its 84-byte header");
    const std::size_t count = checkedCount(loadU32(header + 80), source.size(), name, warnings);

    geometry::TriangleMesh mesh;
    geometry::reserveLarge(mesh.triangles, count);
    // A closed mesh has about half as many vertices as triangles, an open one a little more.
    const std::size_t expectedVertices = count / 2 + count / 16 + 16;
    geometry::reserveLarge(mesh.positions, expectedVertices);
    FloatCornerWelder welder(mesh.positions, expectedVertices, name);
    NormalCheck normals;
    std::vector<char> block(std::min(count, kBlockTriangles) * kRecordBytes);

    for (std::size_t done = 0; done < count;) {
        const std::size_t n = std::min(count - done, kBlockTriangles);
        if (source.read(block.data(), n * kRecordBytes) != n * kRecordBytes)
            fail(name, "read error after triangle " + std::to_string(done));
        for (std::size_t k = 0; k < n; ++k) {
            if (k + kPrefetchAhead < n)
                prefetchCorners(welder, block.data() + (k + kPrefetchAhead) * kRecordBytes);
            float v[12];
            loadFloats(block.data() + k * kRecordBytes, v);
            for (int i = 3; i < 12; ++i) {
                if (!std::isfinite(v[i])) {
                    fail(name, "triangle " + std::to_string(done + k + 1) +
                                   " has a non-finite coordinate");
                }
            }
            const geometry::Vec3 a(v[3], v[4], v[5]), b(v[6], v[7], v[8]), c(v[9], v[10], v[11]);
            normals.add(geometry::Vec3(v[0], v[1], v[2]), a, b, c);
            mesh.triangles.push_back({welder.index(v[3], v[4], v[5]),
                                      welder.index(v[6], v[7], v[8]),
                                      welder.index(v[9], v[10], v[11])});
        }
        done += n;
    }
    normals.report(warnings);
    return mesh;
}

} // namespace geocover::io::detail
