// The `lamina-layers` file of FORMATS.md ("Slice output"): the layers of a
// slice run — regions (outer ring counter-clockwise, holes clockwise, planar
// flag), touch features with the side the material is on, and (an optional
// extension) the layer's warnings — written as JSON, one layer per line, and
// parsed back with every violation reported by its JSON path.
// Pure functions on strings; any thread.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/slice/layer.hpp"

namespace lamina {

// A whole `lamina-layers` document as read back.
struct LayersDocument {
    double tolerance = 0;
    std::vector<Layer> layers;
};

// The complete document, coordinates in full precision (a parse gives back
// exactly the same numbers). The fitted curves are not part of the format.
std::string write_layers_json(const std::vector<Layer>& layers, double tolerance);

// One element of the document's "layers" array.
nlohmann::json layer_to_json(const Layer& layer);

// Throws InputError naming the JSON path of the first thing that is wrong,
// e.g. "lamina-layers: layers[2].regions[0].outer[5]: expected [x, y]".
std::vector<Layer> parse_layers_json(std::string_view text);
LayersDocument parse_layers_document(std::string_view text);

// Spelling of the enums in the file ("point", "line", "curve"; "above", "below").
const char* to_string(TouchType type);
const char* to_string(MaterialSide side);

}  // namespace lamina
