// See gcode_program.hpp.
#include "tests/e2e/support/gcode_program.hpp"

#include <cctype>
#include <stdexcept>

#include "daemon/common/file_io.hpp"
#include "tests/e2e/support/stack.hpp"

namespace lamina::e2e {

namespace {
std::string_view trimmed(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}
}  // namespace

std::string executable_command(std::string_view line) {
    if (auto comment = line.find(';'); comment != std::string_view::npos) line = line.substr(0, comment);
    line = trimmed(line);
    if (auto star = line.rfind('*'); star != std::string_view::npos && star + 1 < line.size() &&
                                      line.find_first_not_of("0123456789", star + 1) == std::string_view::npos)
        line = trimmed(line.substr(0, star));
    if (line.size() > 1 && (line[0] == 'N' || line[0] == 'n') && std::isdigit(static_cast<unsigned char>(line[1]))) {
        std::size_t end = 1;
        while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
        line = trimmed(line.substr(end));
    }
    return std::string(line);
}

std::vector<std::string> executable_program(std::string_view gcode) {
    std::vector<std::string> program;
    while (!gcode.empty()) {
        std::size_t end = gcode.find('\n');
        std::string command = executable_command(gcode.substr(0, end));
        if (!command.empty()) program.push_back(std::move(command));
        if (end == std::string_view::npos) break;
        gcode.remove_prefix(end + 1);
    }
    return program;
}

std::vector<std::string> lamina_slice_program(const std::string& model_path, const std::string& gcode_path,
                                              const std::string& profile, const std::string& material,
                                              const std::map<std::string, std::string>& overrides) {
    std::vector<std::string> argv{binary("daemon/cli/lamina"), "slice", model_path, "-o", gcode_path,
                                  "--profile", profile, "--material", material};
    for (const auto& [key, value] : overrides) {
        argv.push_back("--set");
        argv.push_back(key + "=" + value);
    }
    RunResult r = run(argv);
    if (r.status != 0) throw std::runtime_error("lamina slice failed (" + std::to_string(r.status) + "): " + r.err);
    return executable_program(read_file(gcode_path));
}

}  // namespace lamina::e2e
