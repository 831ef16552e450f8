// Drawing a layer as SVG (see layer_svg.hpp). Coordinates stay in model
// millimetres; the y axis is flipped (SVG's y grows downwards) by writing −y,
// so labels are not mirrored. Layers of cells are drawn from back to front:
// regions, cells (translucent), rings, touches, labels, legend.
#include "core/slice/layer_svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/geometry/box.hpp"
#include "core/slice/layer_json.hpp"

namespace lamina {

namespace {

std::string num(double v) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.5f", v);
    std::string s = buffer;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

std::string escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string xy(Vec2 p) { return num(p.x) + "," + num(-p.y); }

// "M x,y L x,y … Z" for a closed ring.
std::string ring_path(const Ring& ring) {
    std::string d;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        d += i == 0 ? "M" : " L";
        d += xy(ring[i]);
    }
    d += " Z";
    return d;
}

std::string polyline_points(const std::vector<Vec2>& points) {
    std::string out;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i > 0) out += ' ';
        out += xy(points[i]);
    }
    return out;
}

// What the picture must show: regions, touches and (optionally) cells.
Box2 drawn_bounds(const Layer& layer, const SliceDiagnostics* cells) {
    Box2 box;
    for (const Region& r : layer.regions) {
        for (Vec2 p : r.outer) box.add(p);
        for (const Ring& h : r.holes)
            for (Vec2 p : h) box.add(p);
    }
    for (const Touch& t : layer.touches)
        for (Vec2 p : t.points) box.add(p);
    if (cells != nullptr) {
        for (const CellView& c : cells->cells) {
            box.add(cells->origin + Vec2{c.ix * cells->cell_size, c.iy * cells->cell_size});
            box.add(cells->origin + Vec2{(c.ix + 1) * cells->cell_size, (c.iy + 1) * cells->cell_size});
        }
    }
    if (box.empty()) box.add(Vec2{0, 0});
    return box;
}

// Sizes of strokes and text relative to the drawn extent.
struct Scale {
    double extent;  // the larger side of the drawn bounds, mm
    double font() const { return extent / 40; }
    double stroke() const { return extent / 900; }
};

void draw_definitions(std::string& svg, const Scale& s) {
    const double gap = s.font() * 0.4;
    svg += "<defs>\n<pattern id=\"planar-hatch\" patternUnits=\"userSpaceOnUse\" width=\"" + num(gap) +
           "\" height=\"" + num(gap) + "\" patternTransform=\"rotate(45)\">"
           "<rect width=\"" + num(gap) + "\" height=\"" + num(gap) + "\" fill=\"#c7e9c0\"/>"
           "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"" + num(gap) + "\" stroke=\"#238b45\" stroke-width=\"" +
           num(gap * 0.3) + "\"/></pattern>\n</defs>\n";
}

void draw_region_fills(std::string& svg, const Layer& layer) {
    svg += "<g id=\"regions\" fill-rule=\"evenodd\" stroke=\"none\">\n";
    for (std::size_t i = 0; i < layer.regions.size(); ++i) {
        const Region& r = layer.regions[i];
        std::string d = ring_path(r.outer);
        for (const Ring& h : r.holes) {
            d += ' ';
            d += ring_path(h);
        }
        svg += "<path class=\"region";
        svg += r.planar ? " planar" : "";
        svg += "\" data-region=\"" +
               std::to_string(i) + "\" data-holes=\"" + std::to_string(r.holes.size()) + "\" fill=\"" +
               (r.planar ? "url(#planar-hatch)" : "#9ecae1") + "\" d=\"" + d + "\"/>\n";
    }
    svg += "</g>\n";
}

// Cells as horizontal runs of equal state, so a planar layer's area stays a
// few thousand rectangles rather than millions.
void draw_cells(std::string& svg, const SliceDiagnostics& cells, std::map<CellState, std::size_t>& counts) {
    std::vector<CellView> sorted = cells.cells;
    std::sort(sorted.begin(), sorted.end(), [](const CellView& a, const CellView& b) {
        return a.iy != b.iy ? a.iy < b.iy : a.ix < b.ix;
    });
    const double size = cells.cell_size;
    svg += "<g id=\"cells\" opacity=\"0.65\" stroke=\"none\">\n";
    for (std::size_t i = 0; i < sorted.size();) {
        std::size_t j = i + 1;
        while (j < sorted.size() && sorted[j].iy == sorted[i].iy && sorted[j].state == sorted[i].state &&
               sorted[j].ix == sorted[j - 1].ix + 1)
            ++j;
        counts[sorted[i].state] += j - i;
        const Vec2 low = cells.origin + Vec2{sorted[i].ix * size, sorted[i].iy * size};
        svg += "<rect class=\"cell " + std::string(to_string(sorted[i].state)) + "\" x=\"" + num(low.x) +
               "\" y=\"" + num(-(low.y + size)) + "\" width=\"" + num(static_cast<double>(j - i) * size) +
               "\" height=\"" + num(size) + "\" fill=\"" + cell_colour(sorted[i].state) + "\"/>\n";
        i = j;
    }
    svg += "</g>\n";
}

void draw_rings(std::string& svg, const Layer& layer, const Scale& s) {
    svg += "<g id=\"rings\" fill=\"none\">\n";
    for (const Region& r : layer.regions) {
        svg += "<path class=\"outer\" stroke=\"#08519c\" stroke-width=\"" + num(s.stroke() * 2) + "\" d=\"" +
               ring_path(r.outer) + "\"/>\n";
        for (const Ring& h : r.holes)
            svg += "<path class=\"hole\" stroke=\"#d94801\" stroke-width=\"" + num(s.stroke() * 2) +
                   "\" stroke-dasharray=\"" + num(s.stroke() * 8) + "," + num(s.stroke() * 4) + "\" d=\"" +
                   ring_path(h) + "\"/>\n";
    }
    svg += "</g>\n";
}

void draw_label(std::string& svg, Vec2 at, const std::string& text, const Scale& s, const char* colour) {
    svg += "<text class=\"label\" x=\"" + num(at.x + s.font() * 0.6) + "\" y=\"" + num(-at.y - s.font() * 0.6) +
           "\" font-size=\"" + num(s.font()) + "\" fill=\"" + colour + "\">" + escape(text) + "</text>\n";
}

std::string touch_label(const Touch& t) {
    return std::string(to_string(t.type)) + " touch (material " + to_string(t.side) + ")";
}

void draw_touches(std::string& svg, const Layer& layer, const Scale& s) {
    svg += "<g id=\"touches\">\n";
    const char* colour = "#c51b8a";
    for (const Touch& t : layer.touches) {
        if (t.points.empty()) continue;
        const std::string cls = std::string("touch ") + to_string(t.type) + " " + to_string(t.side);
        if (t.type == TouchType::point) {
            const Vec2 p = t.points.front();
            const double r = s.font() * 0.35;
            svg += "<circle class=\"" + cls + "\" cx=\"" + num(p.x) + "\" cy=\"" + num(-p.y) + "\" r=\"" +
                   num(r) + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"" + num(s.stroke() * 3) +
                   "\"/>\n";
            svg += "<path class=\"" + cls + "\" stroke=\"" + colour + "\" stroke-width=\"" + num(s.stroke() * 2) +
                   "\" d=\"M" + xy(p - Vec2{r * 1.6, 0}) + " L" + xy(p + Vec2{r * 1.6, 0}) + " M" +
                   xy(p - Vec2{0, r * 1.6}) + " L" + xy(p + Vec2{0, r * 1.6}) + "\"/>\n";
        } else {
            svg += "<polyline class=\"" + cls + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"" +
                   num(s.stroke() * (t.type == TouchType::line ? 5 : 4)) + "\"" +
                   (t.type == TouchType::curve
                        ? " stroke-dasharray=\"" + num(s.stroke() * 10) + "," + num(s.stroke() * 5) + "\""
                        : std::string()) +
                   " points=\"" + polyline_points(t.points) + "\"/>\n";
            for (Vec2 end : {t.points.front(), t.points.back()})
                svg += "<circle class=\"touch-end\" cx=\"" + num(end.x) + "\" cy=\"" + num(-end.y) + "\" r=\"" +
                       num(s.stroke() * 6) + "\" fill=\"" + colour + "\"/>\n";
        }
        draw_label(svg, t.points.front(), touch_label(t), s, colour);
    }
    svg += "</g>\n";
}

struct LegendEntry {
    std::string colour;
    std::string text;
};

void draw_legend(std::string& svg, const std::vector<LegendEntry>& entries, Vec2 top_left, const Scale& s) {
    svg += "<g id=\"legend\">\n";
    const double line = s.font() * 1.4;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const double y = top_left.y + line * static_cast<double>(i);
        svg += "<rect x=\"" + num(top_left.x) + "\" y=\"" + num(y) + "\" width=\"" + num(s.font()) +
               "\" height=\"" + num(s.font()) + "\" fill=\"" + entries[i].colour +
               "\" stroke=\"#333\" stroke-width=\"" + num(s.stroke()) + "\"/>\n";
        svg += "<text x=\"" + num(top_left.x + s.font() * 1.5) + "\" y=\"" + num(y + s.font() * 0.85) +
               "\" font-size=\"" + num(s.font()) + "\" fill=\"#222\">" + escape(entries[i].text) + "</text>\n";
    }
    svg += "</g>\n";
}

std::vector<LegendEntry> legend_entries(const Layer& layer, const std::map<CellState, std::size_t>& counts) {
    std::vector<LegendEntry> entries;
    std::size_t holes = 0, planar = 0;
    for (const Region& r : layer.regions) {
        holes += r.holes.size();
        planar += r.planar ? 1 : 0;
    }
    entries.push_back({"#9ecae1", std::to_string(layer.regions.size() - planar) + " region(s), outer ring blue"});
    if (planar > 0) entries.push_back({"url(#planar-hatch)", std::to_string(planar) + " planar region(s)"});
    entries.push_back({"#d94801", std::to_string(holes) + " hole(s), dashed"});
    entries.push_back({"#c51b8a", std::to_string(layer.touches.size()) + " touch feature(s)"});
    for (const auto& [state, count] : counts)
        entries.push_back({cell_colour(state), std::string("cell: ") + to_string(state) + " (" +
                                                   std::to_string(count) + ")"});
    return entries;
}

std::string title_text(const Layer& layer, const SvgOptions& options) {
    std::string title = options.title.empty() ? std::string() : options.title + ": ";
    title += "z = " + num(layer.z) + " mm";
    if (options.tolerance_mm > 0) title += ", \xCF\x84 = " + num(options.tolerance_mm) + " mm";
    return title;
}

}  // namespace

const char* cell_colour(CellState state) {
    switch (state) {
        case CellState::empty: return "#ffffff";
        case CellState::weak_below: return "#3060d0";
        case CellState::weak_above: return "#d03030";
        case CellState::strong: return "#555555";
        case CellState::boundary: return "#000000";
        case CellState::interior_boundary: return "#8e2cc0";
        case CellState::planar: return "#2ca25f";
        case CellState::repaired_exterior: return "#f0a030";
        case CellState::exterior: return "#c8c8c8";
    }
    return "#ff00ff";
}

std::string layer_to_svg(const Layer& layer, const SvgOptions& options, const SliceDiagnostics* cells) {
    const SliceDiagnostics* shown_cells = options.show_cells ? cells : nullptr;
    const Box2 box = drawn_bounds(layer, shown_cells);
    const Scale s{std::max({box.max.x - box.min.x, box.max.y - box.min.y, 1.0})};
    const double m = std::max(options.margin_mm, s.font());
    const double title_band = s.font() * 2.5;
    const double legend_width = s.font() * 18;
    // viewBox in flipped coordinates: x from min.x, y from −max.y.
    const double left = box.min.x - m, top = -box.max.y - m - title_band;
    const double width = (box.max.x - box.min.x) + 2 * m + legend_width;
    const double height = std::max((box.max.y - box.min.y) + 2 * m + title_band, s.font() * 16);
    const double height_px = options.width_px * height / width;

    std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(options.width_px) + "\" height=\"" +
           num(height_px) + "\" viewBox=\"" + num(left) + " " + num(top) + " " + num(width) + " " + num(height) +
           "\" font-family=\"sans-serif\">\n";
    const std::string title = title_text(layer, options);
    svg += "<title>" + escape(title) + "</title>\n";
    svg += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(width) + "\" height=\"" +
           num(height) + "\" fill=\"#ffffff\"/>\n";
    draw_definitions(svg, s);
    draw_region_fills(svg, layer);
    std::map<CellState, std::size_t> counts;
    if (shown_cells != nullptr) draw_cells(svg, *shown_cells, counts);
    draw_rings(svg, layer, s);
    draw_touches(svg, layer, s);
    svg += "<text class=\"title\" x=\"" + num(left + m) + "\" y=\"" + num(top + s.font() * 1.6) +
           "\" font-size=\"" + num(s.font() * 1.2) + "\" fill=\"#000\">" + escape(title) + "</text>\n";
    const Vec2 legend_at{box.max.x + m, top + title_band};
    std::vector<LegendEntry> entries = legend_entries(layer, counts);
    draw_legend(svg, entries, legend_at, s);
    for (std::size_t i = 0; i < layer.warnings.size(); ++i)
        svg += "<text class=\"warning\" x=\"" + num(legend_at.x) + "\" y=\"" +
               num(legend_at.y + s.font() * 1.4 * static_cast<double>(entries.size() + 1 + i)) +
               "\" font-size=\"" + num(s.font() * 0.8) + "\" fill=\"#b00\">warning: " +
               escape(layer.warnings[i]) + "</text>\n";
    svg += "</svg>\n";
    return svg;
}

}  // namespace lamina
