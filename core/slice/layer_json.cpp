// Writing and reading the `lamina-layers` format (see layer_json.hpp and
// FORMATS.md). The writer puts one layer per line so a file stays readable
// with ordinary tools; the reader checks every field and names its path.
#include "core/slice/layer_json.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lamina {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "lamina-layers";

json point_to_json(Vec2 p) { return json::array({p.x, p.y}); }

json ring_to_json(const std::vector<Vec2>& ring) {
    json out = json::array();
    for (Vec2 p : ring) out.push_back(point_to_json(p));
    return out;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw InputError(std::string(kFormat) + ": " + (path.empty() ? "(top level)" : path) + ": " +
                     what);
}

std::string join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
}

const json& member(const json& object, const std::string& path, const char* key) {
    auto it = object.find(key);
    if (it == object.end()) fail(path, std::string("missing \"") + key + "\"");
    return *it;
}

const json& array_member(const json& object, const std::string& path, const char* key) {
    const json& value = member(object, path, key);
    if (!value.is_array()) fail(join(path, key), "expected an array");
    return value;
}

double finite_number(const json& value, const std::string& path) {
    if (!value.is_number()) fail(path, "expected a number");
    double v = value.get<double>();
    if (!std::isfinite(v)) fail(path, "not a finite number");
    return v;
}

Vec2 point_from_json(const json& value, const std::string& path) {
    if (!value.is_array() || value.size() != 2) fail(path, "expected [x, y]");
    return {finite_number(value[0], path + "[0]"), finite_number(value[1], path + "[1]")};
}

std::vector<Vec2> points_from_json(const json& value, const std::string& path) {
    if (!value.is_array()) fail(path, "expected an array of [x, y]");
    std::vector<Vec2> out;
    out.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i)
        out.push_back(point_from_json(value[i], path + "[" + std::to_string(i) + "]"));
    return out;
}

Ring ring_from_json(const json& value, const std::string& path) {
    Ring ring = points_from_json(value, path);
    if (ring.size() < 3) fail(path, "a ring needs at least 3 points, got " + std::to_string(ring.size()));
    return ring;
}

Region region_from_json(const json& value, const std::string& path) {
    if (!value.is_object()) fail(path, "expected an object");
    Region region;
    region.outer = ring_from_json(member(value, path, "outer"), path + ".outer");
    if (value.contains("holes")) {
        const json& holes = array_member(value, path, "holes");
        for (std::size_t i = 0; i < holes.size(); ++i)
            region.holes.push_back(ring_from_json(holes[i], path + ".holes[" + std::to_string(i) + "]"));
    }
    if (value.contains("planar")) {
        const json& planar = value["planar"];
        if (!planar.is_boolean()) fail(path + ".planar", "expected true or false");
        region.planar = planar.get<bool>();
    }
    return region;
}

std::string string_member(const json& object, const std::string& path, const char* key) {
    const json& value = member(object, path, key);
    if (!value.is_string()) fail(join(path, key), "expected a string");
    return value.get<std::string>();
}

Touch touch_from_json(const json& value, const std::string& path) {
    if (!value.is_object()) fail(path, "expected an object");
    Touch touch;
    const std::string type = string_member(value, path, "type");
    if (type == "point") touch.type = TouchType::point;
    else if (type == "line") touch.type = TouchType::line;
    else if (type == "curve") touch.type = TouchType::curve;
    else fail(path + ".type", "'" + type + "' is not one of point, line, curve");
    const std::string side = string_member(value, path, "side");
    if (side == "above") touch.side = MaterialSide::above;
    else if (side == "below") touch.side = MaterialSide::below;
    else fail(path + ".side", "'" + side + "' is not one of above, below");
    touch.points = points_from_json(member(value, path, "points"), path + ".points");
    const std::size_t n = touch.points.size();
    if (touch.type == TouchType::point && n != 1)
        fail(path + ".points", "a point touch has exactly 1 point, got " + std::to_string(n));
    if (touch.type == TouchType::line && n != 2)
        fail(path + ".points", "a line touch has exactly 2 points, got " + std::to_string(n));
    if (touch.type == TouchType::curve && n < 2)
        fail(path + ".points", "a curve touch has at least 2 points, got " + std::to_string(n));
    return touch;
}

Layer layer_from_json(const json& value, const std::string& path) {
    if (!value.is_object()) fail(path, "expected an object");
    Layer layer;
    layer.z = finite_number(member(value, path, "z"), path + ".z");
    const json& regions = array_member(value, path, "regions");
    for (std::size_t i = 0; i < regions.size(); ++i)
        layer.regions.push_back(region_from_json(regions[i], path + ".regions[" + std::to_string(i) + "]"));
    const json& touches = array_member(value, path, "touches");
    for (std::size_t i = 0; i < touches.size(); ++i)
        layer.touches.push_back(touch_from_json(touches[i], path + ".touches[" + std::to_string(i) + "]"));
    if (value.contains("warnings")) {
        const json& warnings = array_member(value, path, "warnings");
        for (std::size_t i = 0; i < warnings.size(); ++i) {
            if (!warnings[i].is_string())
                fail(path + ".warnings[" + std::to_string(i) + "]", "expected a string");
            layer.warnings.push_back(warnings[i].get<std::string>());
        }
    }
    return layer;
}

}  // namespace

const char* to_string(TouchType type) {
    switch (type) {
        case TouchType::point: return "point";
        case TouchType::line: return "line";
        case TouchType::curve: return "curve";
    }
    return "unknown";
}

const char* to_string(MaterialSide side) {
    return side == MaterialSide::above ? "above" : "below";
}

json layer_to_json(const Layer& layer) {
    json regions = json::array();
    for (const Region& region : layer.regions) {
        json holes = json::array();
        for (const Ring& hole : region.holes) holes.push_back(ring_to_json(hole));
        regions.push_back(
            {{"outer", ring_to_json(region.outer)}, {"holes", holes}, {"planar", region.planar}});
    }
    json touches = json::array();
    for (const Touch& touch : layer.touches)
        touches.push_back({{"type", to_string(touch.type)},
                           {"side", to_string(touch.side)},
                           {"points", ring_to_json(touch.points)}});
    json out = {{"z", layer.z}, {"regions", regions}, {"touches", touches}};
    if (!layer.warnings.empty()) out["warnings"] = layer.warnings;
    return out;
}

std::string write_layers_json(const std::vector<Layer>& layers, double tolerance) {
    json header = {{"format", kFormat}, {"version", 1}, {"units", "mm"}, {"tolerance", tolerance}};
    // The header's keys in the documented order, then one layer per line.
    std::string out = "{\n";
    for (const char* key : {"format", "version", "units", "tolerance"})
        out += "  \"" + std::string(key) + "\": " + header[key].dump() + ",\n";
    out += "  \"layers\": [";
    for (std::size_t i = 0; i < layers.size(); ++i) {
        out += i == 0 ? "\n    " : ",\n    ";
        out += layer_to_json(layers[i]).dump();
    }
    out += layers.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

LayersDocument parse_layers_document(std::string_view text) {
    json doc = json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.is_discarded()) {
        // Parse again with exceptions on, only to get the position of the error.
        try {
            doc = json::parse(text.begin(), text.end());
        } catch (const json::parse_error& e) {
            throw InputError(std::string(kFormat) + ": not valid JSON: " + e.what());
        }
    }
    if (!doc.is_object()) fail("", "expected an object");
    const std::string format = doc.contains("format") && doc["format"].is_string()
                                   ? doc["format"].get<std::string>()
                                   : std::string();
    if (format != kFormat) fail("format", "expected \"lamina-layers\", got " + doc.value("format", json()).dump());
    const json& version = member(doc, "", "version");
    if (!version.is_number_integer() || version.get<int>() != 1)
        fail("version", "only version 1 is known, got " + version.dump());
    if (doc.contains("units") && doc["units"] != "mm")
        fail("units", "only \"mm\" is known, got " + doc["units"].dump());
    LayersDocument out;
    out.tolerance = finite_number(member(doc, "", "tolerance"), "tolerance");
    if (out.tolerance <= 0) fail("tolerance", "must be > 0");
    const json& layers = array_member(doc, "", "layers");
    out.layers.reserve(layers.size());
    for (std::size_t i = 0; i < layers.size(); ++i)
        out.layers.push_back(layer_from_json(layers[i], "layers[" + std::to_string(i) + "]"));
    return out;
}

std::vector<Layer> parse_layers_json(std::string_view text) {
    return parse_layers_document(text).layers;
}

}  // namespace lamina
