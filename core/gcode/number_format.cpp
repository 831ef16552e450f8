// Trimmed fixed-point formatting (see number_format.hpp).
#include "core/gcode/number_format.hpp"

#include <cmath>
#include <cstdio>

namespace lamina {

std::string format_number(double value, int decimals) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string text = buffer;
    if (text.find('.') != std::string::npos) {
        while (text.back() == '0') text.pop_back();
        if (text.back() == '.') text.pop_back();
    }
    if (text == "-0") text = "0";
    return text;
}

}  // namespace lamina
