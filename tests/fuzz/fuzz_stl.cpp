// libFuzzer target: GeoCover's own STL reader (binary and ASCII, decided from the content), then
// clean-up and PanelMesh on whatever it returns.

#include "fuzz_support.h"
#include "io/stl_reader.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace {
constexpr const char* kName = "fuzz.stl";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const char> bytes(reinterpret_cast<const char*>(data), size);
    geocover::geometry::TriangleMesh mesh;
    try {
        std::vector<std::string> warnings;
        std::string format;
        mesh = geocover::io::readStl(bytes, kName, &warnings, &format);
        if (format != "stl-binary" && format != "stl-ascii")
            __builtin_trap(); // a mesh came back without saying what it was read as
    } catch (const geocover::InputError& error) {
        geocover::fuzz::checkRefusal(error, kName);
        return 0;
    }
    try {
        geocover::fuzz::exercisePanel(std::move(mesh));
    } catch (const geocover::InputError& error) {
        geocover::fuzz::checkRefusal(error, {}); // the mesh checks know no file name
    }
    return 0;
}
