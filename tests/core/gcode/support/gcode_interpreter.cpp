// The test-side G-code interpreter (see gcode_interpreter.hpp).
#include "tests/core/gcode/support/gcode_interpreter.hpp"

#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

namespace lamina::testing {

namespace {

struct Machine {
    Vec3 position;
    double e = 0;
    bool absolute_xyz = true;
    bool absolute_e = true;
    double feed = 0;
    int layer = -1;
    std::string_view type;
};

std::string_view intern(const std::string& text) {
    static std::set<std::string> names;
    return *names.insert(text).first;
}

// Words of a command: letter → number (e.g. "G1 X5 E.2" → G:1 X:5 E:0.2).
bool split_words(const std::string& command, std::string& code, std::map<char, double>& words,
                 std::string& error) {
    std::istringstream in(command);
    std::string token;
    bool first = true;
    while (in >> token) {
        if (first) {
            code = token;
            first = false;
            continue;
        }
        char letter = token[0];
        if (token.size() == 1) {  // a bare axis letter, as in "M84 X Y E"
            words[letter] = 0;
            continue;
        }
        char* end = nullptr;
        double value = std::strtod(token.c_str() + 1, &end);
        if (*end != '\0') {
            error = "bad number in '" + token + "'";
            return false;
        }
        words[letter] = value;
    }
    return !first;
}

void read_comment(const std::string& comment, Machine& m, Program& program) {
    if (comment.rfind("LAYER:", 0) == 0) {
        m.layer = std::atoi(comment.c_str() + 6);
        ++program.layer_count;
    } else if (comment.rfind("TYPE:", 0) == 0) {
        m.type = intern(comment.substr(5));
    }
}

void run_move(const std::string& code, const std::map<char, double>& w, std::size_t line,
              Machine& m, Program& program) {
    Move move;
    move.line = line;
    move.layer = m.layer;
    move.type = m.type;
    move.rapid = code == "G0";
    move.from = m.position;
    Vec3 to = m.position;
    auto axis = [&](char letter, double& coordinate) {
        auto it = w.find(letter);
        if (it != w.end()) coordinate = m.absolute_xyz ? it->second : coordinate + it->second;
    };
    axis('X', to.x);
    axis('Y', to.y);
    axis('Z', to.z);
    if (auto it = w.find('E'); it != w.end()) {
        move.e_delta = m.absolute_e ? it->second - m.e : it->second;
        m.e = m.absolute_e ? it->second : m.e + it->second;
    }
    if (auto it = w.find('F'); it != w.end()) m.feed = it->second;
    move.feed_mm_min = m.feed;
    move.to = to;
    m.position = to;
    program.moves.push_back(move);
}

void run_command(const std::string& command, std::size_t line, Machine& m, Program& program) {
    std::string code, error;
    std::map<char, double> w;
    if (!split_words(command, code, w, error)) {
        program.errors.push_back("line " + std::to_string(line) + ": " + error);
        return;
    }
    if (code == "G0" || code == "G1") {
        run_move(code, w, line, m, program);
    } else if (code == "G90") {
        m.absolute_xyz = true;
        m.absolute_e = true;  // Marlin: G90 also makes E absolute
    } else if (code == "G91") {
        m.absolute_xyz = false;
        m.absolute_e = false;
    } else if (code == "M82") {
        m.absolute_e = true;
    } else if (code == "M83") {
        m.absolute_e = false;
    } else if (code == "G92") {
        if (w.count('X')) m.position.x = w['X'];
        if (w.count('Y')) m.position.y = w['Y'];
        if (w.count('Z')) m.position.z = w['Z'];
        if (w.count('E')) m.e = w['E'];
    } else if (code == "G28") {
        m.position = {0, 0, 0};
    } else if (code == "M104" || code == "M109" || code == "M140" || code == "M190" ||
               code == "M106" || code == "M107" || code == "M73" || code == "M84" ||
               code == "M400") {
        // temperatures, fan, progress, motors: no motion
    } else {
        program.errors.push_back("line " + std::to_string(line) + ": unknown command '" + command + "'");
    }
}

}  // namespace

std::string framing_violation(const std::string& line) {
    if (line.empty()) return "empty line";
    for (char c : line) {
        if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) {
            return "byte outside printable ASCII";
        }
    }
    std::string command = line.substr(0, line.find(';'));
    while (!command.empty() && command.back() == ' ') command.pop_back();
    if (command.empty()) return line[0] == ';' ? "" : "blank command";
    if (command.find_first_of("*(\\") != std::string::npos) return "forbidden character";
    // Frame it with a line number of a long print and its real checksum.
    const std::string framed_body = "N4294967295 " + command;
    int checksum = 0;
    for (char c : framed_body) checksum ^= static_cast<unsigned char>(c);
    const std::string framed = framed_body + "*" + std::to_string(checksum) + "\n";
    if (framed.size() > 95) return "framed length " + std::to_string(framed.size()) + " > 95";
    return "";
}

Program interpret(const std::vector<std::string>& lines) {
    Program program;
    Machine m;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& line = lines[i];
        if (std::string why = framing_violation(line); !why.empty()) {
            program.errors.push_back("line " + std::to_string(i + 1) + " '" + line + "': " + why);
            continue;
        }
        const std::size_t semicolon = line.find(';');
        std::string command = line.substr(0, semicolon);
        while (!command.empty() && command.back() == ' ') command.pop_back();
        if (semicolon != std::string::npos) read_comment(line.substr(semicolon + 1), m, program);
        if (!command.empty()) run_command(command, i + 1, m, program);
    }
    return program;
}

}  // namespace lamina::testing
