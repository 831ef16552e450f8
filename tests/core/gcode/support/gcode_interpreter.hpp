// An independent G-code interpreter for the tests: written from the Marlin
// documentation, sharing no code with the writer. It runs a program line by
// line and records every move with its layer (";LAYER:n"), its feature type
// (";TYPE:…"), start and end position and the filament it pushes (ΔE, in
// absolute or relative mode). It also checks the PROTOCOL framing rules on
// every line on its own. Anything it does not understand is an error, so a
// test cannot pass on G-code nobody checked.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina::testing {

struct Move {
    std::size_t line = 0;   // 1-based line number in the program
    int layer = -1;         // -1 before the first ";LAYER:"
    std::string_view type;  // the last ";TYPE:" seen (interned: stays valid)
    bool rapid = false;     // G0
    Vec3 from, to;
    double e_delta = 0;     // filament pushed (negative: retraction)
    double feed_mm_min = 0;
};

struct Program {
    std::vector<Move> moves;
    std::vector<std::string> errors;  // unknown commands, framing violations
    int layer_count = 0;              // number of ";LAYER:" comments
};

// Framing check of one line: empty string when the line is fine, else why not.
std::string framing_violation(const std::string& line);

Program interpret(const std::vector<std::string>& lines);

}  // namespace lamina::testing
