// Test support: reads ../shared/models/analytic_nurbs_solids.txt (MODELS.md
// section 1), exact rational surfaces made by an independent generator, into
// NurbsSurface values keyed by their SURFACE name.
#pragma once

#include <map>
#include <string>

#include "core/nurbs/surface.hpp"

namespace lamina::test {

// Parses the text format; throws std::runtime_error naming the line on bad input.
std::map<std::string, NurbsSurface> parse_analytic_solids(const std::string& text);

// The parsed contents of the shared file (read once).
const std::map<std::string, NurbsSurface>& analytic_solids();

// One surface by name; throws std::runtime_error if the file lacks it.
const NurbsSurface& analytic_surface(const std::string& name);

}  // namespace lamina::test
