// Line validation at generation time (see line_rules.hpp).
#include "core/gcode/line_rules.hpp"

#include "core/error.hpp"

namespace lamina {

namespace {

std::string printable(std::string_view line) {
    std::string out;
    for (char c : line) {
        if (c >= 0x20 && c < 0x7f) out += c;
        else out += '?';
    }
    return out;
}

[[noreturn]] void reject(std::string_view line, const std::string& reason) {
    throw InputError("G-code line '" + printable(line) + "': " + reason);
}

}  // namespace

std::string_view command_text(std::string_view line) {
    std::string_view command = line.substr(0, line.find(';'));
    while (!command.empty() && (command.back() == ' ' || command.back() == '\t')) {
        command.remove_suffix(1);
    }
    return command;
}

std::size_t worst_case_framed_length(std::string_view command) {
    // 'N' + digits + ' ' + command + '*' + up to 3 checksum digits + '\n'
    return 1 + kLineNumberDigitsBudget + 1 + command.size() + 1 + 3 + 1;
}

void validate_gcode_line(std::string_view line) {
    if (line.empty()) reject(line, "empty line");
    for (char c : line) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '\r' || c == '\n') reject(line, "contains a line break");
        if (byte < 0x20 || byte > 0x7e) reject(line, "contains a byte that is not printable ASCII");
    }
    std::string_view command = command_text(line);
    if (command.empty()) {
        if (line.front() == ';') return;  // a comment line: never framed
        reject(line, "no command before the comment");
    }
    if (command.front() == ' ') reject(line, "starts with a blank");
    for (char c : command) {
        if (c == '*') reject(line, "contains '*' (the checksum separator)");
        if (c == '(' || c == '\\') reject(line, std::string("contains '") + c + "'");
    }
    const std::size_t framed = worst_case_framed_length(command);
    if (framed > kMaxFramedLineBytes) {
        reject(line, "framed length " + std::to_string(framed) + " bytes exceeds " +
                         std::to_string(kMaxFramedLineBytes));
    }
}

}  // namespace lamina
