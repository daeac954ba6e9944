#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace geocover {

/// Bad input from outside (a file, a parameter, a coordinate): the message names what is wrong
/// and is shown to the user as it is, on one line. Thrown at the point of detection, caught at
/// the boundary.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message)
        : std::runtime_error(oneLine(message)) {}

private:
    /// Control characters written as escapes ("\n", "\x07"): a line break inside a quoted name
    /// (a JSON key, a file name, a token) would otherwise split the promised single line.
    static std::string oneLine(const std::string& text) {
        std::string out;
        out.reserve(text.size());
        for (const char ch : text) {
            const auto c = static_cast<unsigned char>(ch);
            if (c >= 0x20 && c != 0x7f) {
                out += ch;
            } else if (c == '\n' || c == '\r' || c == '\t') {
                out += c == '\n' ? "\\n" : c == '\r' ? "\\r" : "\\t";
            } else {
                char escape[5];
                std::snprintf(escape, sizeof escape, "\\x%02x", c);
                out += escape;
            }
        }
        return out;
    }
};

} // namespace geocover
