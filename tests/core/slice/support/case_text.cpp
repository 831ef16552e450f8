// Test messages and names (see case_text.hpp).
#include "tests/core/slice/support/case_text.hpp"

#include <cstdio>

#include "tests/core/slice/support/section_metrics.hpp"

namespace lamina::testing {

std::string number_text(double value, const char* format) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, format, value);
    return buffer;
}

// Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "(" + string.
std::string point_text(Vec2 p) {
    std::string out = "(";
    out += number_text(p.x);
    out += ", ";
    out += number_text(p.y);
    out += ")";
    return out;
}

std::string name_number(double value) {
    std::string s = number_text(value, "%.5f");
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    for (char& c : s) c = c == '.' ? 'p' : c == '-' ? 'm' : c;
    return s;
}

std::string describe(const Layer& layer) {
    std::string out = std::to_string(layer.regions.size()) + " region(s)";
    for (const Region& r : layer.regions)
        out += " [" + std::to_string(r.outer.size()) + " points, " + std::to_string(r.holes.size()) +
               " hole(s), area " + number_text(region_area(r)) + (r.planar ? ", planar" : "") + "]";
    out += ", " + std::to_string(layer.touches.size()) + " touch(es)";
    for (const Touch& t : layer.touches) {
        out += std::string(" [") + (t.type == TouchType::point ? "point" : t.type == TouchType::line ? "line" : "curve") +
               ", material " + (t.side == MaterialSide::above ? "above" : "below");
        if (t.points.empty()) out += " (no points)";
        for (std::size_t k = 0; k < t.points.size() && k < 2; ++k)
            out += " (" + number_text(t.points[k].x) + ", " + number_text(t.points[k].y) + ")";
        out += "]";
    }
    for (const std::string& w : layer.warnings) out += "; warning: " + w;
    return out;
}

std::string describe(const ExactSection& section, double tolerance) {
    std::string out = std::to_string(section.regions.size()) + " region(s)";
    for (const ExactRegion& r : section.regions) {
        out += " [" + r.description;
        if (r.thin && r.thin->thickness <= tolerance) out += ", or " + r.thin->feature.describe() + " (thinner than τ)";
        out += "]";
    }
    out += ", " + std::to_string(section.touches.size()) + " touch(es)";
    for (const ExactTouch& t : section.touches) out += " [" + t.describe() + "]";
    for (const ExactTouch& t : section.tolerated_touches)
        if (t.gap <= tolerance) out += " (tolerated: " + t.describe() + ")";
    if (section.regions_may_merge) out += " (regions meet at points: may merge)";
    return out;
}

}  // namespace lamina::testing
