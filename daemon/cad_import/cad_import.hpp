// Reads STEP (AP203/AP214/AP242) and IGES files into Lamina's Model with
// OpenCASCADE: every solid becomes a body, every face a trimmed NURBS face
// (its surface converted to a B-spline, its wires turned into (u, v) trim
// loops, its orientation from the face's). Lengths come in millimetres
// (OpenCASCADE converts the file's units). This is edge code: it opens the
// file itself, because OpenCASCADE's IGES reader reads only from a path.
// Runs on whichever thread calls it (the CLI, or a daemon job's worker).
#pragma once

#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace lamina {

struct CadImportOptions {
    // Trim loops are discretised so that their 3D chord error stays within
    // this (τ/10 for the default τ = 0.02 mm).
    double trim_chord_error_mm = 0.002;
};

// What OpenCASCADE itself says about one imported solid, and what Lamina
// sees of it, so a wrong trim or a leaky shell is reported, not printed.
struct ImportedSolidReport {
    std::string name;
    int face_count = 0;
    bool closed = false;          // every edge is shared by two faces
    double occt_volume_mm3 = 0;   // OpenCASCADE's own volume of the solid
    double lamina_volume_mm3 = 0; // the volume bounded by Lamina's trimmed faces
};

struct CadImport {
    Model model;
    std::vector<ImportedSolidReport> solids;
    std::vector<std::string> warnings;  // each names the solid or shell it is about
};

// Throws InputError naming the file and the reason (unreadable, no shape,
// no solid or shell, unsupported extension).
CadImport import_cad_file(const std::string& path, const CadImportOptions& options = {});

// True for .step .stp .iges .igs (any letter case).
bool is_cad_file(const std::string& path);

}  // namespace lamina
