// The native model format `lamina-nurbs` (FORMATS.md): a strict reader and an
// exact writer. The reader takes the file's bytes (core/ does no I/O) and
// refuses every malformed input with an InputError that names the source, the
// body (index and name), the face index and the field, e.g.
//   "part.json: body 0 'sphere' face 2 control_points[1][3][3] (w): weight -1 must be > 0".
// Nothing is guessed or repaired; unknown fields are refused too, so a typo
// ("revesed") cannot silently fall back to a default.
//
// Units: "mm", "cm", "m" and "in" are accepted. A model in cm, m or in is
// converted to millimetres by multiplying every control point by the defined
// factor (10, 1000, 25.4; one correctly rounded product per coordinate;
// weights, knots and trim loops are parameters and do not change), so the
// returned Model always has units "mm". Any other unit is refused.
//
// The writer prints every double in its shortest form that parses back to the
// same bits, so write → parse gives a bit-identical Model. Layout: one
// control-point row per line, everything else compact.
// Pure functions; any thread.
#pragma once

#include <string>
#include <string_view>

#include "core/model/model.hpp"

namespace lamina {

// `source_name` (usually the file name) starts every error message.
Model parse_model_json(std::string_view text, const std::string& source_name);

// Throws InputError for a value it could not write faithfully (NaN, infinity).
std::string write_model_json(const Model& model);

// How many millimetres one `units` is (1 for "mm", 10 for "cm", 1000 for "m",
// 25.4 for "in"), or 0 for a unit the format does not know.
double millimetres_per_unit(std::string_view units);

}  // namespace lamina
