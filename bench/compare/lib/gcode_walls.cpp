// Outer walls from G-code and the contours they bound (see gcode_walls.hpp).
#include "bench/compare/lib/gcode_walls.hpp"

#include "bench/compare/lib/clipper_rings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

#include <polyclipping/clipper.hpp>

namespace lamina::compare {
namespace {


// The number after `letter` among the words of a G-code line, if present.
std::optional<double> word(std::string_view line, char letter) {
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] == ';') break;
        if (line[i] != letter || (i > 0 && line[i - 1] != ' ')) continue;
        const std::string text(line.substr(i + 1, 32));
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str()) return v;
    }
    return std::nullopt;
}

bool starts_with(std::string_view line, std::string_view prefix) { return line.substr(0, prefix.size()) == prefix; }

bool is_command(std::string_view line, std::string_view command) {
    return starts_with(line, command) && (line.size() == command.size() || line[command.size()] == ' ');
}

struct Reader {
    std::vector<std::string> wall_types;
    std::vector<WallLayer> layers;
    bool relative_xyz = false, relative_e = false, in_wall = false;
    double x = 0, y = 0, z = 0, e = 0;
    std::vector<Vec2> current;

    // Every height something is extruded at is a layer, walls or not.
    void enter_layer() {
        if (layers.empty() || std::abs(layers.back().print_z - z) > 1e-6) layers.push_back({z, {}});
    }

    void finish_polyline() {
        if (current.size() >= 3) layers.back().loops.push_back(std::move(current));
        current.clear();
    }

    void move(std::string_view line) {
        const double nx = word(line, 'X').value_or(relative_xyz ? 0 : x) + (relative_xyz ? x : 0);
        const double ny = word(line, 'Y').value_or(relative_xyz ? 0 : y) + (relative_xyz ? y : 0);
        const double nz = word(line, 'Z').value_or(relative_xyz ? 0 : z) + (relative_xyz ? z : 0);
        const std::optional<double> ew = word(line, 'E');
        const double ne = ew ? (relative_e ? e + *ew : *ew) : e;
        const bool moves_xy = nx != x || ny != y;
        const bool extrudes = moves_xy && ne > e + 1e-9;
        if (nz != z) finish_polyline();
        const bool extrudes_in_layer = extrudes && nz == z;
        if (extrudes_in_layer) enter_layer();
        if (extrudes_in_layer && in_wall) {
            if (current.empty()) current.push_back({x, y});
            current.push_back({nx, ny});
        } else if (moves_xy || ne < e) {
            finish_polyline();
        }
        x = nx, y = ny, z = nz, e = ne;
    }

    void line(std::string_view text) {
        if (starts_with(text, ";TYPE:")) {
            finish_polyline();
            std::string_view type = text.substr(6);
            while (!type.empty() && (type.back() == '\r' || type.back() == ' ')) type.remove_suffix(1);
            in_wall = std::find(wall_types.begin(), wall_types.end(), type) != wall_types.end();
        } else if (is_command(text, "G0") || is_command(text, "G1")) {
            move(text);
        } else if (is_command(text, "G2") || is_command(text, "G3")) {
            finish_polyline();  // arcs are not followed: the wall is cut there
            x = word(text, 'X').value_or(x), y = word(text, 'Y').value_or(y);
            if (const auto ew = word(text, 'E')) e = relative_e ? e + *ew : *ew;
        } else if (is_command(text, "G90")) {
            relative_xyz = false;
        } else if (is_command(text, "G91")) {
            relative_xyz = true;
        } else if (is_command(text, "M82")) {
            relative_e = false;
        } else if (is_command(text, "M83")) {
            relative_e = true;
        } else if (is_command(text, "G92")) {
            if (const auto ew = word(text, 'E')) e = *ew;
        }
    }
};

}  // namespace

std::vector<WallLayer> read_outer_walls(std::string_view gcode, const std::vector<std::string>& wall_types) {
    Reader reader;
    reader.wall_types = wall_types;
    std::size_t start = 0;
    while (start < gcode.size()) {
        std::size_t end = gcode.find('\n', start);
        if (end == std::string_view::npos) end = gcode.size();
        reader.line(gcode.substr(start, end - start));
        start = end + 1;
    }
    reader.finish_polyline();
    return reader.layers;
}

Layer contour_from_walls(const WallLayer& walls, double half_line_width, Vec2 shift, double z) {
    ClipperLib::Clipper fill;
    for (const std::vector<Vec2>& loop : walls.loops) fill.AddPath(to_clipper(loop, shift), ClipperLib::ptSubject, true);
    ClipperLib::Paths filled, grown;
    fill.Execute(ClipperLib::ctUnion, filled, ClipperLib::pftEvenOdd, ClipperLib::pftEvenOdd);
    ClipperLib::ClipperOffset offset(4.0);
    offset.AddPaths(filled, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
    offset.Execute(grown, half_line_width * kClipperScale);
    ClipperLib::Clipper tidy;
    tidy.AddPaths(grown, ClipperLib::ptSubject, true);
    ClipperLib::PolyTree tree;
    tidy.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    Layer layer;
    layer.z = z;
    layer.regions = regions_of(tree);
    return layer;
}

}  // namespace lamina::compare
