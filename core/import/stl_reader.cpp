// STL parsing and the mesh → model conversion (see stl_reader.hpp).
#include "core/import/stl_reader.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "core/error.hpp"
#include "core/import/mesh_orientation.hpp"

namespace lamina {
namespace {

std::string format_mm(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

float read_float(const char* p) {
    float f;
    std::memcpy(&f, p, sizeof f);
    return f;
}

bool looks_binary(std::string_view bytes) {
    if (bytes.size() < 84) return false;
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, sizeof n);
    return bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n);
}

std::vector<Triangle> parse_binary(std::string_view bytes, const std::string& source) {
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, sizeof n);
    std::vector<Triangle> out;
    out.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const char* f = bytes.data() + 84 + 50 * static_cast<std::size_t>(i) + 12;  // skip the normal
        Vec3 v[3];
        for (int k = 0; k < 3; ++k)
            v[k] = {read_float(f + 12 * k), read_float(f + 12 * k + 4), read_float(f + 12 * k + 8)};
        for (const Vec3& p : v)
            if (!finite(p))
                throw InputError(source + ": facet " + std::to_string(i) + " has a coordinate that is not a finite number");
        out.push_back({v[0], v[1], v[2]});
    }
    return out;
}

std::vector<Triangle> parse_ascii(std::string_view bytes, const std::string& source) {
    std::istringstream in{std::string(bytes)};
    std::string word;
    std::vector<Triangle> out;
    std::vector<Vec3> vertices;
    std::size_t facet = 0;
    while (in >> word) {
        if (word == "vertex") {
            std::string xs, ys, zs;
            if (!(in >> xs >> ys >> zs))
                throw InputError(source + ": facet " + std::to_string(facet) + ": a vertex has fewer than three coordinates");
            Vec3 p;
            try {
                std::size_t used = 0;
                p.x = std::stod(xs, &used);
                if (used != xs.size()) throw std::invalid_argument(xs);
                p.y = std::stod(ys, &used);
                if (used != ys.size()) throw std::invalid_argument(ys);
                p.z = std::stod(zs, &used);
                if (used != zs.size()) throw std::invalid_argument(zs);
            } catch (const std::exception&) {
                throw InputError(source + ": facet " + std::to_string(facet) + ": a vertex coordinate is not a number");
            }
            if (!finite(p))
                throw InputError(source + ": facet " + std::to_string(facet) + " has a coordinate that is not a finite number");
            vertices.push_back(p);
        } else if (word == "endfacet") {
            if (vertices.size() != 3)
                throw InputError(source + ": facet " + std::to_string(facet) + " has " +
                                 std::to_string(vertices.size()) + " vertices, not 3");
            out.push_back({vertices[0], vertices[1], vertices[2]});
            vertices.clear();
            ++facet;
        }
    }
    if (!vertices.empty())
        throw InputError(source + ": the file ends inside facet " + std::to_string(facet) + " (truncated)");
    return out;
}

Face flat_face(const Triangle& t) {
    // S(u, v) = (1−u)(1−v)·a + (1−u)v·b + u·c: the triangle, with its edge at
    // u = 1 collapsed onto c. Su × Sv points along −(b−a)×(c−a), so a
    // counter-clockwise (outward) winding is marked reversed.
    Face face;
    NurbsSurface& s = face.surface;
    s.degree_u = 1;
    s.degree_v = 1;
    s.knots_u = {0, 0, 1, 1};
    s.knots_v = {0, 0, 1, 1};
    s.rows = 2;
    s.cols = 2;
    s.control_points = {{t.a, 1}, {t.b, 1}, {t.c, 1}, {t.c, 1}};
    face.reversed = true;
    return face;
}

}  // namespace

std::vector<Triangle> parse_stl(std::string_view bytes, const std::string& source) {
    if (bytes.empty()) throw InputError(source + ": the file is empty");
    std::vector<Triangle> triangles;
    if (looks_binary(bytes)) {
        triangles = parse_binary(bytes, source);
    } else if (bytes.substr(0, std::min<std::size_t>(bytes.size(), 512)).find("solid") != std::string_view::npos) {
        triangles = parse_ascii(bytes, source);
    } else {
        throw InputError(source + ": neither a binary STL (size does not match its facet count) nor an ASCII STL");
    }
    if (triangles.empty()) throw InputError(source + ": the mesh has no facets");
    return triangles;
}

MeshImport mesh_to_model(std::vector<Triangle> triangles, const std::string& name, const MeshImportOptions& options) {
    MeshImport result;
    const MeshRepair repair = repair_mesh(triangles, options.weld_distance_mm);
    if (repair.corners_welded)
        result.warnings.push_back(name + ": " + std::to_string(repair.corners_welded) +
                                  " facet corners moved onto a neighbour's within " +
                                  format_mm(options.weld_distance_mm) + " mm (gaps closed)");
    if (repair.degenerate_dropped)
        result.warnings.push_back(name + ": dropped " + std::to_string(repair.degenerate_dropped) + " degenerate facets");
    if (repair.duplicates_dropped)
        result.warnings.push_back(name + ": dropped " + std::to_string(repair.duplicates_dropped) + " duplicated facets");
    if (repair.hanging_dropped)
        result.warnings.push_back(name + ": dropped " + std::to_string(repair.hanging_dropped) +
                                  " facets of open sheets hanging off the closed surface at shared edges (they "
                                  "bound no volume)");
    if (repair.flipped)
        result.warnings.push_back(name + ": turned " + std::to_string(repair.flipped) +
                                  " facets whose winding disagreed with their neighbours");
    if (repair.open_edges)
        result.warnings.push_back(name + ": " + std::to_string(repair.open_edges) +
                                  " edges belong to one facet only (the mesh has gaps)");
    if (repair.non_manifold_edges)
        result.warnings.push_back(name + ": " + std::to_string(repair.non_manifold_edges) +
                                  " edges are shared by more than two facets");
    if (triangles.empty()) throw InputError(name + ": every facet is degenerate");
    Body body;
    body.name = name;
    body.faces.reserve(triangles.size());
    for (const Triangle& t : triangles) body.faces.push_back(flat_face(t));
    result.triangle_count = triangles.size();
    result.model.bodies.push_back(std::move(body));
    return result;
}

}  // namespace lamina
