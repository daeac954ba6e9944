// libFuzzer target: the assimp import path (io::readMeshFile for OBJ, PLY and OFF, with the
// guards that keep known assimp hangs away), then clean-up and PanelMesh. readMeshFile takes a
// path, as the programs call it: each input is written to one scratch file per process, named
// after the format its first bytes suggest, so the committed corpus holds plain mesh files.

#include "fuzz_support.h"
#include "io/mesh_reader.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

/// "ply" for a PLY magic, "off" when the first word is an OFF keyword (OFF, COFF, NOFF ...),
/// "obj" otherwise (assimp's OBJ reader takes anything, so mutated junk is best tried there).
std::string extensionFor(std::string_view bytes) {
    if (bytes.starts_with("ply"))
        return "ply";
    const std::string_view firstWord = bytes.substr(0, bytes.find_first_of(" \t\r\n"));
    if (firstWord.size() <= 6 && firstWord.ends_with("OFF"))
        return "off";
    return "obj";
}

/// The per-process scratch folder, removed on a normal exit (libFuzzer exits through exit()).
class ScratchDir {
public:
    ScratchDir()
        : m_dir(fs::temp_directory_path() / ("geocover-fuzz-assimp-" + std::to_string(getpid()))) {
        fs::create_directories(m_dir);
    }
    ~ScratchDir() {
        std::error_code ignored;
        fs::remove_all(m_dir, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    fs::path write(std::string_view bytes, const std::string& extension) const {
        const fs::path file = m_dir / ("input." + extension);
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out.flush()) {
            std::perror("fuzz_assimp: cannot write the scratch file");
            std::abort();
        }
        return file;
    }

private:
    fs::path m_dir;
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ScratchDir scratch;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const fs::path file = scratch.write(bytes, extensionFor(bytes));
    geocover::io::ReadResult result;
    try {
        result = geocover::io::readMeshFile(file);
    } catch (const geocover::InputError& error) {
        geocover::fuzz::checkRefusal(error, file.string());
        return 0;
    }
    try {
        geocover::fuzz::exercisePanel(std::move(result.mesh));
    } catch (const geocover::InputError& error) {
        geocover::fuzz::checkRefusal(error, {}); // the mesh checks know no file name
    }
    return 0;
}
