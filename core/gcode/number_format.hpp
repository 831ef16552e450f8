// Numbers as G-code wants them: fixed decimals with trailing zeros and a
// trailing point removed, and no negative zero ("10", "10.5", "-0.25").
#pragma once

#include <string>

namespace lamina {

std::string format_number(double value, int decimals);

}  // namespace lamina
