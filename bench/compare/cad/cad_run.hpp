// The shared STEP models in the comparison (issue 8): each file is imported
// by Lamina's STEP importer (daemon/cad_import) for the point-based slicer
// and meshed by OpenCASCADE's BRepMesh for the tessellation baseline, and
// both are scored against OpenCASCADE's exact section (occt_shape.hpp) at
// the heights of the model's horizontal planar faces (the touch heights of a
// CAD part), 1e-3 mm below and above them, and at four ordinary heights.
// Runs on the calling thread; OpenCASCADE is used from one thread only, so
// all STEP models run one after the other on the same thread.
#pragma once

#include <string>
#include <vector>

#include "bench/compare/lib/comparison_run.hpp"

namespace lamina::compare {

struct CadModelFile {
    std::string name;  // as the report names it
    std::string path;
};

// The STEP models in `models_dir` (*.step, *.stp), by name.
std::vector<CadModelFile> shared_step_models(const std::string& models_dir);

// Runs one STEP model; a model that cannot be read is reported in `failures`.
RunResult run_cad_model(const Plan& plan, const CadModelFile& file, bool verbose, std::vector<std::string>& failures);

}  // namespace lamina::compare
