// The emergency parser (see emergency_parser.hpp).
#include "drivers/mock/emergency_parser.hpp"

namespace lamina {

namespace {
bool is_m112_line(const std::string& line) {
    std::size_t pos = line.find_first_not_of(' ');
    if (pos == std::string::npos) return false;
    if (line[pos] == 'N') {  // skip the line number, as Marlin's EP_N state does
        ++pos;
        while (pos < line.size() && (line[pos] == '-' || (line[pos] >= '0' && line[pos] <= '9')))
            ++pos;
        while (pos < line.size() && line[pos] == ' ') ++pos;
    }
    if (line.compare(pos, 4, "M112") != 0) return false;
    pos += 4;
    return pos == line.size() || line[pos] == ' ' || line[pos] == '*';
}
}  // namespace

bool EmergencyParser::feed(char c) {
    if (c == '\n' || c == '\r') {
        bool hit = is_m112_line(line_);
        line_.clear();
        return hit;
    }
    if (line_.size() < 32) line_.push_back(c);
    return false;
}

}  // namespace lamina
