#include "format_guards.h"

#include "file_access.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace geocover::io::detail {
namespace {

/// Headers are a few hundred bytes; one of more than this is not a PLY header.
constexpr std::size_t kMaxPlyHeaderBytes = std::size_t{1} << 20;

std::string_view trimmed(std::string_view line) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos)
        return {};
    const auto last = line.find_last_not_of(" \t\r");
    return line.substr(first, last - first + 1);
}

/// Splits off the first space-separated word of text.
std::string_view nextWord(std::string_view& text) {
    const auto start = text.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos) {
        text = {};
        return {};
    }
    text.remove_prefix(start);
    const auto end = std::min(text.find_first_of(" \t\r\n"), text.size());
    const std::string_view word = text.substr(0, end);
    text.remove_prefix(end);
    return word;
}

/// A count as assimp reads it (strtoul10: the leading digits, "12abc" is 12, "abc" is 0), but
/// without its 32-bit wrap-around: saturated, so a huge count is never mistaken for a small one.
std::uint64_t parseCount(std::string_view word) {
    std::uint64_t value = 0;
    for (const char c : word) {
        if (c < '0' || c > '9')
            break;
        const auto digit = static_cast<std::uint64_t>(c - '0');
        if (value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10)
            return std::numeric_limits<std::uint64_t>::max();
        value = value * 10 + digit;
    }
    return value;
}

struct PlyType {
    std::string_view name;
    std::uint64_t bytes;
};

constexpr PlyType kPlyTypes[] = {
    {"char", 1},   {"int8", 1},    {"uchar", 1},  {"uint8", 1},   {"short", 2}, {"int16", 2},
    {"ushort", 2}, {"uint16", 2},  {"int", 4},    {"int32", 4},   {"uint", 4},  {"uint32", 4},
    {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8},
};

/// Bytes of a PLY scalar type in binary files (1 for unknown names: assimp refuses those).
std::uint64_t plyTypeBytes(std::string_view type) {
    for (const PlyType& known : kPlyTypes)
        if (type == known.name)
            return known.bytes;
    return 1;
}

/// One "element" of a PLY header: its count and the fewest bytes one instance can take.
struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t minBytes = 0;
};

/// Adds a "property" line's share to the element's smallest instance size.
void addPlyProperty(PlyElement& element, std::string_view rest, bool binary) {
    std::string_view type = nextWord(rest);
    if (type == "list")
        type = nextWord(rest); // the count's type; the list itself may be empty
    // In text every value takes a digit and a separator at least.
    element.minBytes += binary ? plyTypeBytes(type) : 2;
}

/// assimp allocates every element a PLY header declares before reading any data, so a header
/// that declares billions (a damaged digit) would take gigabytes: the counts must fit the file.
void checkPlyCounts(const std::vector<PlyElement>& elements, std::uint64_t dataBytes,
                    const std::string& name) {
    std::uint64_t needed = 0;
    for (const PlyElement& element : elements) {
        const std::uint64_t each = std::max<std::uint64_t>(element.minBytes, 1);
        if (element.count > (dataBytes - std::min(needed, dataBytes)) / each) {
            fail(name, "PLY header declares " + std::to_string(element.count) + " " + element.name +
                           " elements, more than the " + std::to_string(dataBytes) +
                           " bytes after the header can hold");
        }
        needed += element.count * each;
    }
}

void checkPlyHeader(const std::filesystem::path& file) {
    std::uint64_t size = 0;
    std::ifstream in = openForReading(file, size);
    std::string line;
    std::size_t consumed = 0;
    bool binary = false;
    std::vector<PlyElement> elements;
    while (consumed < kMaxPlyHeaderBytes && std::getline(in, line)) {
        consumed += line.size() + 1;
        std::string_view rest = trimmed(line);
        if (rest == "end_header") {
            checkPlyCounts(elements, size - std::min<std::uint64_t>(consumed, size), file.string());
            return;
        }
        const std::string_view keyword = nextWord(rest);
        if (keyword == "format") {
            binary = nextWord(rest).starts_with("binary");
        } else if (keyword == "element") {
            PlyElement& element = elements.emplace_back();
            element.name = std::string(nextWord(rest)).substr(0, 40);
            element.count = parseCount(nextWord(rest));
        } else if (keyword == "property" && !elements.empty()) {
            addPlyProperty(elements.back(), rest, binary);
        }
    }
    fail(file.string(), "damaged PLY header (no 'end_header' line)");
}

/// Reads an OFF text the way assimp 5.2's OFF importer does: header tokens (comment lines
/// skipped), then one line a vertex, then one line a face; lines end at \r, \n, \f or NUL, run
/// together, and are cut at 4096 characters. Only as far as needed to judge the file.
class OffScanner {
public:
    explicit OffScanner(std::string_view text)
        : m_text(text) {}

    char at(std::size_t i) const { return i < m_text.size() ? m_text[i] : '\0'; }
    std::size_t position() const { return m_pos; }
    void skip(std::size_t n) { m_pos += n; }
    bool startsWith(std::string_view word) const {
        return m_text.substr(std::min(m_pos, m_text.size())).starts_with(word);
    }

    /// assimp's NextToken: spaces and line ends, and whole lines that start with '#'.
    void nextToken() {
        skipSpacesAndLineEnds();
        while (at(m_pos) == '#' || at(m_pos) == '\n' || at(m_pos) == '\r') {
            while (at(m_pos) != '\r' && at(m_pos) != '\n' && at(m_pos) != '\0')
                ++m_pos;
            skipSpacesAndLineEnds();
        }
    }

    /// assimp's strtoul10 on the text here (saturated instead of wrapping, see parseCount).
    std::uint64_t number() {
        const std::size_t start = m_pos;
        while (at(m_pos) >= '0' && at(m_pos) <= '9')
            ++m_pos;
        return parseCount(m_text.substr(start, m_pos - start));
    }

    /// assimp's GetNextLine: false at the end of the text.
    bool nextLine(std::string_view& line) {
        if (at(m_pos) == '\0')
            return false;
        const std::size_t start = m_pos;
        while (!isLineEnd(at(m_pos)) && m_pos - start < 4096)
            ++m_pos;
        line = m_text.substr(start, m_pos - start);
        m_lineStart = start;
        while (isLineEnd(at(m_pos)) && at(m_pos) != '\0')
            ++m_pos;
        return true;
    }

    /// Line number (from 1) of the last line nextLine returned.
    std::size_t lineNumber() const {
        return 1 + static_cast<std::size_t>(
                       std::count(m_text.begin(), m_text.begin() + m_lineStart, '\n'));
    }

private:
    static bool isLineEnd(char c) { return c == '\r' || c == '\n' || c == '\0' || c == '\f'; }
    void skipSpacesAndLineEnds() {
        while (at(m_pos) == ' ' || at(m_pos) == '\t' || at(m_pos) == '\r' || at(m_pos) == '\n')
            ++m_pos;
    }

    std::string_view m_text;
    std::size_t m_pos = 0;
    std::size_t m_lineStart = 0;
};

/// The header as assimp 5.2 reads it: an optional keyword (ST, C, N, 4, n prefixes, then "OFF";
/// "n" adds a dimension), then the vertex, face and edge counts.
std::pair<std::uint64_t, std::uint64_t> readOffHeader(OffScanner& scan) {
    scan.nextToken();
    bool dimensioned = false;
    for (const std::string_view prefix : {"ST", "C", "N", "4"})
        if (scan.startsWith(prefix))
            scan.skip(prefix.size());
    if (scan.startsWith("n")) {
        dimensioned = true;
        scan.skip(1);
    }
    if (scan.startsWith("OFF"))
        scan.skip(3);
    scan.nextToken();
    if (dimensioned) {
        scan.number();
        scan.nextToken();
    }
    const std::uint64_t vertices = scan.number();
    scan.nextToken();
    const std::uint64_t faces = scan.number();
    scan.nextToken();
    scan.number(); // edges
    scan.nextToken();
    return {vertices, faces};
}

/// assimp 5.2's OFF importer allocates the declared vertices and faces before reading them, so
/// the counts must fit the file. It also drops a face line with 0 or more than 9 corners (a
/// comment, a big polygon) while still counting down the faces it expects: some faces are then
/// silently lost, and with more such lines than declared faces the count wraps round and assimp
/// reads far past its face array. Such files are refused with the line that is wrong.
void checkOffFile(const std::filesystem::path& file) {
    std::uint64_t size = 0;
    std::ifstream in = openForReading(file, size);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::string_view view = text;
    if (view.starts_with("\xEF\xBB\xBF"))
        view.remove_prefix(3); // assimp drops a UTF-8 byte-order mark first
    OffScanner scan(view);
    const auto [vertices, faces] = readOffHeader(scan);
    // Every vertex and face takes a line of at least one value and its line end.
    const std::uint64_t lines = (view.size() - std::min(scan.position(), view.size())) / 2;
    if (vertices > lines || faces > lines - vertices) {
        fail(file.string(), "OFF header declares " + std::to_string(vertices) + " vertices and " +
                                std::to_string(faces) + " faces, more than the " +
                                std::to_string(size) + "-byte file can hold");
    }
    std::string_view line;
    for (std::uint64_t v = 0; v < vertices; ++v)
        if (!scan.nextLine(line))
            return; // assimp reports the short file itself
    for (std::uint64_t f = 0; f < faces && scan.nextLine(line); ++f) {
        std::string_view rest = line.substr(std::min(line.find_first_not_of(" \t"), line.size()));
        const std::uint64_t corners = parseCount(rest);
        if (corners >= 1 && corners <= 9)
            continue;
        const std::string where = "OFF line " + std::to_string(scan.lineNumber());
        if (corners > 9) {
            fail(file.string(), where + ": a face with " + std::to_string(corners) +
                                    " corners (faces of more than 9 corners cannot be read)");
        }
        fail(file.string(), where +
                                ": expected a face (its corner count, then the corners), "
                                "found '" +
                                std::string(rest.substr(0, 40)) + "'");
    }
}

} // namespace

void guardAgainstAssimpTraps(const std::filesystem::path& file, const std::string& ext) {
    if (ext == "ply")
        checkPlyHeader(file);
    else if (ext == "off")
        checkOffFile(file);
}

} // namespace geocover::io::detail
