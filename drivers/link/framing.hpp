// Framing of host → printer lines (PROTOCOL.md, "Framing"): every line goes out
// as `N<n> <text>*<cs>\n` with cs the decimal XOR of every byte before '*'.
// Validation happens when G-code is produced, so a bad line is refused with a
// message naming it long before a print could loop on it. Pure code, any thread.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace lamina::link {

// Marlin's MAX_CMD_SIZE is 96 including the terminating NUL: a framed line
// (without the newline) must not exceed 95 bytes or Marlin drops its tail.
inline constexpr std::size_t kMaxFramedLineBytes = 95;
// Line numbers budgeted when a line is validated before its number is known:
// 8 digits cover 99,999,999 lines, far more than any print.
inline constexpr int kBudgetedLineNumberDigits = 8;
// The longest body that always frames within kMaxFramedLineBytes:
// "N" + 8 digits + " " + body + "*" + 3 checksum digits.
inline constexpr std::size_t kMaxBodyBytes =
    kMaxFramedLineBytes - 1 - kBudgetedLineNumberDigits - 1 - 1 - 3;

// XOR of every byte of `bytes` (0..255).
int line_checksum(std::string_view bytes);

// `N<n> <text>*<cs>` without the newline. Throws InputError if `text` is not
// a valid body or the framed line would exceed kMaxFramedLineBytes.
std::string encode_line(long long n, std::string_view text);

// The G-code of one source line without its comment (`;…`) and without the
// surrounding blanks: "G1 X1 ; move" → "G1 X1"; ";only" → "".
std::string strip_comment(std::string_view line);

// Throws InputError("<where>: <why>: '<text>'") unless `text` is a sendable
// body: non-empty, printable ASCII, no CR/LF, no '*', '(' , '\\' or ';', and
// short enough to frame within 95 bytes with any budgeted line number.
void validate_body(std::string_view text, const std::string& where);

// strip_comment, then validate_body; nullopt for a line that is only a
// comment or blank (nothing to send). `where` names the line in errors,
// e.g. "part.gcode line 17".
std::optional<std::string> prepare_gcode_line(std::string_view raw, const std::string& where);

}  // namespace lamina::link
