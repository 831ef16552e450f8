// See job_settings.hpp.
#include "daemon/laminad/job_settings.hpp"

#include <cstdlib>

#include "core/error.hpp"

namespace lamina {

double take_tolerance(std::map<std::string, std::string>& overrides, double fallback) {
    double tolerance = fallback;
    for (const char* key : {"tolerance", "tolerance_mm"}) {
        auto it = overrides.find(key);
        if (it == overrides.end()) continue;
        char* end = nullptr;
        tolerance = std::strtod(it->second.c_str(), &end);
        if (end == it->second.c_str() || *end != '\0' || !(tolerance >= 0.001 && tolerance <= 1))
            throw InputError(std::string("settings.") + key + ": '" + it->second + "' is not a tolerance in [0.001, 1] mm");
        overrides.erase(it);
    }
    return tolerance;
}

}  // namespace lamina
