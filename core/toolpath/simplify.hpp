// Fewer vertices on a loop without moving it by more than a tolerance
// (Douglas–Peucker, closed form): finely discretised contours would otherwise
// become thousands of tiny G-code moves that the serial link and the
// printer's planner cannot keep up with.
#pragma once

#include "core/slice/layer.hpp"

namespace lamina::toolpath {

// Every removed vertex lies within `tolerance_mm` of the simplified loop.
Ring simplify_loop(const Ring& loop, double tolerance_mm);

}  // namespace lamina::toolpath
