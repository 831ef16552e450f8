// Writing the comparison report: docs/comparison.md (tables, generated from
// the run's rows) and the SVG pictures beside it in docs/comparison/.
// Runs on the main thread after the measurements; writes files.
#pragma once

#include <string>
#include <vector>

#include "bench/compare/lib/comparison_run.hpp"

namespace lamina::compare {

struct RunContext {
    std::string command;                    // as typed
    std::string date_utc;                   // start of the run
    std::string machine;                    // nproc, CPU model, load average at start
    int jobs = 1;                           // worker threads
    double total_seconds = 0;               // wall time of the measurements
    double cpu_seconds = 0;                 // CPU time of bench_compare's threads
    double child_cpu_seconds = 0;           // CPU time of the other slicers' processes
    std::string load_at_end;                // load average when the measurements ended
    std::string external_slicers;           // what was found of prusa-slicer / CuraEngine
    std::string external_settings;          // how they were run
    std::vector<std::string> example_models;
    std::vector<std::string> step_models;   // the STEP models in the run
    std::string step_note;                  // why STEP models are absent, or which files were left out
    std::vector<std::string> failures;      // models that could not be run
};

// Writes `markdown_path` and the SVGs into `svg_dir` (created); `svg_link`
// is the folder as the markdown links it (relative). Throws std::runtime_error
// naming the file that cannot be written.
void write_report(const RunResult& result, const Plan& plan, const RunContext& context,
                  const std::string& markdown_path, const std::string& svg_dir, const std::string& svg_link);

}  // namespace lamina::compare
