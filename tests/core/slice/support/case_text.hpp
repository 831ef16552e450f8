// Text for the slicer tests' messages and names: a number, a layer and an
// exact section each in one line, so that a failing case says what it got
// and what it expected without a debugger.
#pragma once

#include <string>

#include "core/slice/layer.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::testing {

std::string number_text(double value, const char* format = "%.6g");
// "(x, y)" with number_text's digits.
std::string point_text(Vec2 p);
// A number as test names allow it (letters, digits, '_'): "39p999" for
// 39.999, "m2p5" for −2.5.
std::string name_number(double value);
// Regions (points, holes, area, planar flag), touches (type, side, first
// points) and warnings.
std::string describe(const Layer& layer);
// Regions (and the feature a region thinner than τ may come out as),
// touches, and the touches and merges the comparison tolerates at τ.
std::string describe(const ExactSection& section, double tolerance);

}  // namespace lamina::testing
