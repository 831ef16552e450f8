// Heating and cooling (see heater_model.hpp).
#include "drivers/mock/heater_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lamina {

void Heater::advance(double seconds) {
    if (seconds <= 0) return;
    if (target > 0 && temperature < target) {
        const double needed = (target - temperature) / heat_rate_per_s;
        if (needed >= seconds) {
            temperature += heat_rate_per_s * seconds;
            return;
        }
        temperature = target;  // then it holds the target
        return;
    }
    const double floor = std::max(target, ambient);
    if (temperature > floor) {
        // Cool towards the room; a heater with a target holds it from above.
        temperature = ambient + (temperature - ambient) * std::exp(-seconds / cool_time_constant_s);
        temperature = std::max(temperature, floor);
    }
}

int Heater::power() const {
    if (target <= 0) return 0;
    if (heating()) return 127;
    return 40;  // holding
}

bool Heater::reached(bool heating_only) const {
    if (heating_only && temperature >= target - 1.0) return true;
    return std::abs(temperature - target) <= 1.0;
}

std::string Heaters::report() const {
    char text[128];
    std::snprintf(text, sizeof text, "T:%.2f /%.2f B:%.2f /%.2f @:%d B@:%d", hotend.temperature,
                  hotend.target, bed.temperature, bed.target, hotend.power(), bed.power());
    return text;
}

}  // namespace lamina
