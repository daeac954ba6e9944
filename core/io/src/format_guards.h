#pragma once

#include <filesystem>
#include <string>

namespace geocover::io::detail {

/// Refuses inputs known to hang assimp 5.2 or make it allocate without bound before they reach
/// it, with the usual "<file>: <problem>" InputError. ext is the lowercase extension without
/// the dot. Known so far (found by mutating small valid files, then by tests/fuzz/fuzz_assimp):
/// a PLY file whose header has no "end_header" line makes assimp's PLY parser loop forever;
/// PLY and OFF headers whose element counts exceed what the file can hold make assimp allocate
/// them all up front (a 50-byte file asking for gigabytes).
void guardAgainstAssimpTraps(const std::filesystem::path& file, const std::string& ext);

} // namespace geocover::io::detail
