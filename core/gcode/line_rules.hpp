// The PROTOCOL framing rules every G-code line must obey when it is
// produced (docs PROTOCOL.md, "Framing"): printable ASCII only, no CR/LF, no
// '*', '(' or '\' in the command, no empty command, and the framed form
// "N<n> <command>*<checksum>\n" never longer than 95 bytes, for any line
// number the link may use. Comment-only lines (";…") are for files and
// viewers; the link strips comments before framing.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace lamina {

inline constexpr std::size_t kMaxFramedLineBytes = 95;
// Line numbers are counted up to 10 digits (far past 2^32): the length check
// assumes the widest number and a three-digit checksum.
inline constexpr std::size_t kLineNumberDigitsBudget = 10;

// The command part of a line: everything before ';', without trailing blanks.
std::string_view command_text(std::string_view line);

// Bytes of "N<n> <command>*<cs>\n" for the widest line number and checksum.
std::size_t worst_case_framed_length(std::string_view command);

// Throws InputError "G-code line '…': <rule broken>" if the line breaks a rule.
void validate_gcode_line(std::string_view line);

}  // namespace lamina
