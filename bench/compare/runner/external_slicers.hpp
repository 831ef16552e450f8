// PrusaSlicer and CuraEngine as further rows of the comparison, when their
// binaries are on PATH: each example model is written as a binary STL file
// (the tessellation at t = 0.1 mm) and sliced by the whole program, timed as
// a process. They are skipped, and the report says so, when absent. Runs
// child processes from the main thread.
#pragma once

#include <string>
#include <vector>

namespace lamina::compare {

// Markdown describing what was found and, for each program found, a table of
// whole-process times per model. `work_dir` receives the STL and G-code files.
std::string run_external_slicers(const std::vector<std::string>& models, const std::string& work_dir);

}  // namespace lamina::compare
