// The oracle of the end-to-end prints: the G-code that the `lamina`
// executable writes (`lamina slice MODEL -o FILE.gcode`, same profile,
// material and overrides as the daemon's job) reduced to what a printer
// executes: comments and blank lines removed (they never reach the wire), and
// any line number and checksum stripped (the mock logs commands without them).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace lamina::e2e {

// One G-code line as the printer executes it, or "" for a line that sends
// nothing: "N12 G1 X5 ; perimeter*71" → "G1 X5".
std::string executable_command(std::string_view line);

// Every executable command of a G-code text, in order.
std::vector<std::string> executable_program(std::string_view gcode);

// Runs `lamina slice MODEL -o OUT --profile P --material M [--set K=V]...` and
// returns the executable program it wrote; throws std::runtime_error with the
// tool's message when it fails.
std::vector<std::string> lamina_slice_program(const std::string& model_path, const std::string& gcode_path,
                                              const std::string& profile, const std::string& material,
                                              const std::map<std::string, std::string>& overrides = {});

}  // namespace lamina::e2e
