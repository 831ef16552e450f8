// The subcommands of the `lamina` tool (inspect, slice, send, mock-printer,
// ports, …). Each lives in its own command_<name>.cpp and registers itself
// with a static RegisterCommand, so adding a command touches no other file.
// A command returns the process exit status: 0 success, 1 runtime failure,
// 2 bad input or usage (FORMATS.md).
#pragma once

#include <string>
#include <vector>

namespace lamina::cli {

struct Command {
    std::string name;
    std::string usage;    // one line: "inspect MODEL [--tolerance T] [--layer-height H]"
    std::string summary;  // one sentence for `lamina --help`
    int (*run)(const std::vector<std::string>& args);
};

const std::vector<Command>& all_commands();

struct RegisterCommand {
    explicit RegisterCommand(Command command);
};

}  // namespace lamina::cli
