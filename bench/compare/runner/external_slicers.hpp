// PrusaSlicer and CuraEngine as further rows of the comparison, when their
// binaries are on PATH (CuraEngine also needs Cura's fdmprinter.def.json):
// the tessellation of each model at each chord tolerance t is written as a
// binary STL file, sliced by the whole program (timed as a process: wall
// time and the child's CPU time), and the layers are read back from the
// G-code's outer walls (bench/compare/lib/gcode_walls.hpp) and scored
// against the exact section at each layer's slicing plane. Absent programs
// are skipped, and the report says which were present. Runs child processes
// from whichever worker thread runs the model (one at a time per thread).
#pragma once

#include <string>

#include "bench/compare/lib/comparison_run.hpp"

namespace lamina::compare {

struct ExternalSlicers {
    std::string prusa;            // path of prusa-slicer, or empty
    std::string cura;             // path of CuraEngine, or empty
    std::string cura_definition;  // fdmprinter.def.json, or empty
    std::string work_dir;         // STL and G-code files go here
    bool any() const { return !prusa.empty() || (!cura.empty() && !cura_definition.empty()); }
};

ExternalSlicers find_external_slicers(const std::string& work_dir);

// Markdown lines saying what was found (and what was not, and why).
std::string describe(const ExternalSlicers& found);

// The settings both are run with (for the report).
std::string external_settings_description();

// The plan's hook that runs both on one mesh (see comparison_run.hpp).
MeshHook external_slicer_hook(const ExternalSlicers& found);

}  // namespace lamina::compare
