// Framing and validation of outgoing G-code lines (see framing.hpp).
#include "drivers/link/framing.hpp"

#include <string>

#include "core/error.hpp"

namespace lamina::link {

namespace {

std::string quoted(std::string_view text) {
    std::string out = "'";
    for (char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7f) {
            out += c;
        } else {
            static const char* hex = "0123456789abcdef";
            out += "\\x";
            out += hex[byte >> 4];
            out += hex[byte & 15];
        }
    }
    return out + "'";
}

// Why `text` cannot be sent, or nullptr if it can (length not checked here).
const char* body_problem(std::string_view text) {
    if (text.empty()) return "empty line";
    for (char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '\r' || c == '\n') return "line break inside the line";
        if (byte < 0x20 || byte >= 0x7f) return "not printable ASCII";
        if (c == '*') return "'*' is reserved for the checksum";
        if (c == '(') return "'(' comments are not understood by Marlin";
        if (c == '\\') return "'\\' is not allowed";
        if (c == ';') return "';' comment left in the line";
    }
    if (text.front() == ' ' || text.back() == ' ') return "leading or trailing blank";
    return nullptr;
}

}  // namespace

int line_checksum(std::string_view bytes) {
    unsigned value = 0;
    for (char c : bytes) value ^= static_cast<unsigned char>(c);
    return static_cast<int>(value);
}

std::string encode_line(long long n, std::string_view text) {
    if (n < 0) throw InputError("line number " + std::to_string(n) + " is negative");
    if (const char* problem = body_problem(text)) {
        throw InputError("line N" + std::to_string(n) + ": " + problem + ": " + quoted(text));
    }
    std::string framed = "N";
    framed += std::to_string(n);
    framed += ' ';
    framed.append(text);
    const int cs = line_checksum(framed);
    framed += '*';
    framed += std::to_string(cs);
    if (framed.size() > kMaxFramedLineBytes) {
        throw InputError("line N" + std::to_string(n) + ": framed line is " +
                         std::to_string(framed.size()) + " bytes, more than Marlin's " +
                         std::to_string(kMaxFramedLineBytes) + ": " + quoted(text));
    }
    return framed;
}

std::string strip_comment(std::string_view line) {
    const std::size_t semicolon = line.find(';');
    if (semicolon != std::string_view::npos) line = line.substr(0, semicolon);
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!line.empty() && blank(line.front())) line.remove_prefix(1);
    while (!line.empty() && blank(line.back())) line.remove_suffix(1);
    return std::string(line);
}

void validate_body(std::string_view text, const std::string& where) {
    if (const char* problem = body_problem(text)) {
        throw InputError(where + ": " + problem + ": " + quoted(text));
    }
    if (text.size() > kMaxBodyBytes) {
        throw InputError(where + ": line is " + std::to_string(text.size()) +
                         " bytes; at most " + std::to_string(kMaxBodyBytes) +
                         " fit in Marlin's 95-byte frame: " + quoted(text));
    }
}

std::optional<std::string> prepare_gcode_line(std::string_view raw, const std::string& where) {
    std::string text = strip_comment(raw);
    if (text.empty()) return std::nullopt;
    validate_body(text, where);
    return text;
}

}  // namespace lamina::link
