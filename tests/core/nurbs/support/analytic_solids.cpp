// Parser of the analytic_nurbs_solids.txt format:
//   SURFACE name / degree_u p degree_v q / knots_u ... / knots_v ... /
//   ncp_u n ncp_v m / "i j x y z w" lines / END ; '#' starts a comment.
#include "tests/core/nurbs/support/analytic_solids.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lamina::test {
namespace {

std::string strip_comment(const std::string& line) {
    const auto hash = line.find('#');
    return hash == std::string::npos ? line : line.substr(0, hash);
}

[[noreturn]] void fail(int line_number, const std::string& message) {
    throw std::runtime_error("analytic_nurbs_solids.txt line " + std::to_string(line_number) +
                             ": " + message);
}

std::vector<double> read_numbers(std::istringstream& in) {
    std::vector<double> numbers;
    double value = 0;
    while (in >> value) numbers.push_back(value);
    return numbers;
}

}  // namespace

std::map<std::string, NurbsSurface> parse_analytic_solids(const std::string& text) {
    std::map<std::string, NurbsSurface> result;
    std::istringstream lines(text);
    std::string raw;
    int line_number = 0;
    std::string name;
    NurbsSurface surface;
    while (std::getline(lines, raw)) {
        ++line_number;
        std::istringstream in(strip_comment(raw));
        std::string keyword;
        if (!(in >> keyword)) continue;
        if (keyword == "SURFACE") {
            if (!(in >> name)) fail(line_number, "SURFACE without a name");
            surface = NurbsSurface{};
        } else if (keyword == "degree_u") {
            std::string degree_v_keyword;
            if (!(in >> surface.degree_u >> degree_v_keyword >> surface.degree_v)) {
                fail(line_number, "bad degree line");
            }
        } else if (keyword == "knots_u") {
            surface.knots_u = read_numbers(in);
        } else if (keyword == "knots_v") {
            surface.knots_v = read_numbers(in);
        } else if (keyword == "ncp_u") {
            std::string ncp_v_keyword;
            if (!(in >> surface.rows >> ncp_v_keyword >> surface.cols)) {
                fail(line_number, "bad ncp line");
            }
            surface.control_points.assign(static_cast<std::size_t>(surface.rows * surface.cols),
                                          WeightedPoint{});
        } else if (keyword == "END") {
            if (name.empty()) fail(line_number, "END without SURFACE");
            result[name] = surface;
            name.clear();
        } else {
            const int i = std::stoi(keyword);
            int j = 0;
            WeightedPoint cp;
            if (!(in >> j >> cp.point.x >> cp.point.y >> cp.point.z >> cp.weight)) {
                fail(line_number, "bad control point line");
            }
            if (i < 0 || i >= surface.rows || j < 0 || j >= surface.cols) {
                fail(line_number, "control point index out of range");
            }
            surface.cp(i, j) = cp;
        }
    }
    return result;
}

const std::map<std::string, NurbsSurface>& analytic_solids() {
    static const std::map<std::string, NurbsSurface> solids = [] {
        const std::string path =
            std::string(LAMINA_SHARED_DIR) + "/models/analytic_nurbs_solids.txt";
        std::ifstream file(path);
        if (!file) throw std::runtime_error("cannot open " + path);
        std::ostringstream text;
        text << file.rdbuf();
        return parse_analytic_solids(text.str());
    }();
    return solids;
}

const NurbsSurface& analytic_surface(const std::string& name) {
    const auto& solids = analytic_solids();
    const auto found = solids.find(name);
    if (found == solids.end())
        throw std::runtime_error("no SURFACE " + name + " in the analytic file");
    return found->second;
}

}  // namespace lamina::test
