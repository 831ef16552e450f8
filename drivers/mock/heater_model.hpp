// The mock printer's heaters: a hot end and a bed that heat at a fixed rate
// towards their target and cool exponentially towards the room, in simulated
// seconds. Exact for any step size, so the result does not depend on how
// often the firmware model looks. Pure code.
#pragma once

#include <string>

namespace lamina {

struct Heater {
    double temperature;
    double target = 0;
    double heat_rate_per_s;  // °C per second while below target
    double cool_time_constant_s;
    double ambient;

    void advance(double seconds);
    bool heating() const { return target > 0 && temperature < target - 0.01; }
    // Marlin's PWM value as printed after @: (0…127).
    int power() const;
    // Within TEMP_WINDOW (1 °C) of the target; with heating_only, a heater
    // above its target also counts (M109 S does not wait to cool).
    bool reached(bool heating_only) const;
};

struct Heaters {
    Heater hotend{21.0, 0, 4.0, 90.0, 21.0};
    Heater bed{20.5, 0, 1.5, 240.0, 20.5};

    void advance(double seconds) {
        hotend.advance(seconds);
        bed.advance(seconds);
    }
    // "T:21.00 /0.00 B:20.50 /0.00 @:0 B@:0" as in Marlin's print_heater_states.
    std::string report() const;
};

}  // namespace lamina
