// `lamina`: the command-line tool. Dispatches to the registered subcommands
// and turns the errors they let through into one clear line on stderr with
// the exit status of FORMATS.md (2 bad input/usage, 1 runtime failure).
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "daemon/cli/command.hpp"
#include "daemon/common/arguments.hpp"

namespace lamina::cli {

namespace {
std::vector<Command>& registry() {
    static std::vector<Command> commands;
    return commands;
}

void print_help(std::ostream& out) {
    out << "usage: lamina COMMAND [ARGS]\n\ncommands:\n";
    std::vector<Command> sorted = registry();
    std::sort(sorted.begin(), sorted.end(),
              [](const Command& a, const Command& b) { return a.name < b.name; });
    for (const Command& c : sorted) out << "  " << c.usage << "\n      " << c.summary << "\n";
    out << "\n'lamina COMMAND --help' shows a command's options.\n";
}
}  // namespace

const std::vector<Command>& all_commands() { return registry(); }

RegisterCommand::RegisterCommand(Command command) { registry().push_back(std::move(command)); }

}  // namespace lamina::cli

int main(int argc, char** argv) {
    using namespace lamina::cli;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        print_help(args.empty() ? std::cerr : std::cout);
        return args.empty() ? 2 : 0;
    }
    const auto& commands = all_commands();
    auto found = std::find_if(commands.begin(), commands.end(),
                              [&](const Command& c) { return c.name == args[0]; });
    if (found == commands.end()) {
        std::cerr << "lamina: unknown command '" << args[0] << "' (see 'lamina --help')\n";
        return 2;
    }
    std::vector<std::string> rest(args.begin() + 1, args.end());
    try {
        return found->run(rest);
    } catch (const lamina::UsageError& e) {
        std::cerr << "lamina " << found->name << ": " << e.what() << "\n  usage: lamina "
                  << found->usage << "\n";
        return 2;
    } catch (const lamina::InputError& e) {
        std::cerr << "lamina " << found->name << ": " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "lamina " << found->name << ": " << e.what() << "\n";
        return 1;
    }
}
