// Marlin's receive side, line by line, as GCodeQueue::get_serial_commands and
// gcode_line_checks do it (Marlin 2.1): characters are collected up to CR/LF,
// ';' starts a comment that runs to the end of the line, a backspace erases,
// anything past MAX_CMD_SIZE - 1 = 95 characters is lost, empty lines are
// skipped. A line starting with N is then checked in Marlin's order: line
// number == last + 1 (unless it is an M110), a '*' checksum present, the
// checksum right. Pure code; the firmware model owns the state.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace lamina {

inline constexpr std::size_t marlin_max_cmd_size = 96;

// Collects characters into lines the way Marlin's serial reader does.
class MarlinLineReader {
  public:
    // Feeds one character; returns a complete, non-empty line at CR/LF.
    std::optional<std::string> feed(char c);
    // Forgets a half-received line (after an error drains the buffer).
    void clear();

  private:
    std::string buffer_;
    bool in_comment_ = false;
};

struct LineCheck {
    enum class Verdict { accepted, wrong_line_number, no_checksum, checksum_mismatch };
    Verdict verdict = Verdict::accepted;
    std::optional<long long> n;  // the line's own number when it had one
    long long new_last_n = 0;    // what Marlin's last_N becomes when accepted (M110: its N)
    bool is_m110 = false;
    std::string command;  // the text without N and checksum, trimmed: "G1 X10"
};

// Checks a line from MarlinLineReader against the last accepted number.
LineCheck check_marlin_line(std::string_view line, long long last_n);

// Marlin's error text for a failed check, without the "Error:" prefix and
// the number: "checksum mismatch, Last Line: ".
const char* marlin_error_text(LineCheck::Verdict verdict);

// The checksum Marlin expects: XOR of every byte.
int xor_checksum(std::string_view bytes);

}  // namespace lamina
