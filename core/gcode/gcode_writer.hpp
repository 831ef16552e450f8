// The Marlin G-code writer: turns extrusion paths into G0/G1 lines with
// trimmed numbers, computes E (length × line width × layer height ÷ filament
// cross-section × flow, absolute or relative per profile), retracts and
// unretracts around long travels (with optional z-hop), and validates every
// line against the PROTOCOL framing rules as it is produced. Coordinates in
// are the model's; the writer adds the placement offset.
#pragma once

#include <string>
#include <vector>

#include "core/gcode/machine_state.hpp"
#include "core/gcode/print_settings.hpp"
#include "core/toolpath/toolpath.hpp"

namespace lamina {

class GcodeWriter {
public:
    GcodeWriter(const PrintSettings& settings, Vec2 offset_xy);

    void comment(const std::string& text);      // ";text"
    void command(const std::string& line);      // any line, validated
    void set_e_mode();                          // G90 and M82 or M83, G92 E0
    void reset_e();                             // G92 E0 (absolute E only)
    void retract();
    void move_to_z(double z_mm);
    // Travels to the path's start, unretracts, extrudes it at `speed_mm_s`.
    void extrude(const toolpath::ExtrusionPath& path, double speed_mm_s, double layer_height_mm);

    // Filament per millimetre of line at this layer height.
    double filament_per_mm(double layer_height_mm) const;

    const MachineState& state() const { return state_; }
    std::vector<std::string> take_lines();

private:
    void emit(std::string line);
    void travel_to(Vec2 xy);
    void unretract();
    std::string feed_word(double mm_min);
    std::string e_word(double delta);
    std::string xy_words(Vec2 xy) const;
    Vec2 rounded(Vec2 model_xy) const;

    PrintSettings settings_;
    Vec2 offset_;
    double xy_speed_limit_mm_s_;
    MachineState state_;
    std::vector<std::string> lines_;
};

}  // namespace lamina
