// SVG plots and layer pictures (see svg_plot.hpp).
#include "bench/compare/runner/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace lamina::compare {
namespace {

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

std::string label_number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

// The first `n` bytes of s, shortened so no UTF-8 character is cut.
std::string utf8_prefix(const std::string& s, std::size_t n) {
    if (s.size() <= n) return s;
    while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;
    return s.substr(0, n);
}

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else out += c;
    }
    return out;
}

struct Axis {
    double lo, hi;
    bool log;
    double map(double v, double a, double b) const {
        const double f = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
        return a + f * (b - a);
    }
};

Axis axis_for(const std::vector<double>& values, bool log) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : values) lo = std::min(lo, v), hi = std::max(hi, v);
    if (values.empty()) lo = 1, hi = 10;
    if (log) {
        lo = std::pow(10.0, std::floor(std::log10(lo)));
        hi = std::pow(10.0, std::ceil(std::log10(hi)));
        if (hi <= lo) hi = lo * 10;
    } else {
        lo = std::min(lo, 0.0);
        hi = hi <= lo ? lo + 1 : hi * 1.1;
    }
    return {lo, hi, log};
}

std::vector<double> ticks(const Axis& a) {
    std::vector<double> out;
    if (a.log) {
        for (double v = a.lo; v <= a.hi * 1.0001; v *= 10) out.push_back(v);
    } else {
        for (int k = 0; k <= 5; ++k) out.push_back(a.lo + (a.hi - a.lo) * k / 5);
    }
    return out;
}

void ring_path(std::string& d, const std::vector<Vec2>& ring, const Axis& ax, const Axis& ay, double x0, double size) {
    for (std::size_t k = 0; k < ring.size(); ++k)
        d.append(k == 0 ? "M" : "L")
            .append(num(ax.map(ring[k].x, x0, x0 + size)))
            .append(" ")
            .append(num(ay.map(ring[k].y, 40 + size, 40)))
            .append(" ");
    if (!ring.empty()) d += "Z ";
}

}  // namespace

std::string line_plot_svg(const PlotSpec& spec, const std::vector<PlotSeries>& series) {
    const double W = 560, H = 380, left = 70, right = 150, top = 40, bottom = 50;
    std::vector<double> xs, ys;
    for (const PlotSeries& s : series)
        for (auto [x, y] : s.points) xs.push_back(x), ys.push_back(y);
    const Axis ax = axis_for(xs, true), ay = axis_for(ys, spec.log_y);
    std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" + num(H) +
                      "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    out += "<text x=\"" + num(W / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" + escape(spec.title) + "</text>\n";
    const double x0 = left, x1 = W - right, y0 = H - bottom, y1 = top;
    for (double t : ticks(ax)) {
        const double x = ax.map(t, x0, x1);
        out += "<line x1=\"" + num(x) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x) + "\" y2=\"" + num(y1) + "\" stroke=\"#ddd\"/>";
        out += "<text x=\"" + num(x) + "\" y=\"" + num(y0 + 16) + "\" text-anchor=\"middle\">" + label_number(t) + "</text>\n";
    }
    for (double t : ticks(ay)) {
        const double y = ay.map(t, y0, y1);
        out += "<line x1=\"" + num(x0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y) + "\" stroke=\"#ddd\"/>";
        out += "<text x=\"" + num(x0 - 6) + "\" y=\"" + num(y + 4) + "\" text-anchor=\"end\">" + label_number(t) + "</text>\n";
    }
    out += "<rect x=\"" + num(x0) + "\" y=\"" + num(y1) + "\" width=\"" + num(x1 - x0) + "\" height=\"" + num(y0 - y1) +
           "\" fill=\"none\" stroke=\"black\"/>\n";
    out += "<text x=\"" + num((x0 + x1) / 2) + "\" y=\"" + num(H - 12) + "\" text-anchor=\"middle\">" + escape(spec.x_label) + "</text>\n";
    out += "<text transform=\"translate(16 " + num((y0 + y1) / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
           escape(spec.y_label) + "</text>\n";
    for (std::size_t i = 0; i < series.size(); ++i) {
        const PlotSeries& s = series[i];
        std::string pts;
        for (auto [x, y] : s.points) {
            const double px = ax.map(x, x0, x1), py = ay.map(y, y0, y1);
            pts += num(px) + "," + num(py) + " ";
            out += "<circle cx=\"" + num(px) + "\" cy=\"" + num(py) + "\" r=\"4\" fill=\"" + s.color + "\"/>";
        }
        out += "\n<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + s.color + "\" stroke-width=\"2\"/>\n";
        const double ly = top + 20 + 20 * static_cast<double>(i);
        out += "<rect x=\"" + num(x1 + 12) + "\" y=\"" + num(ly - 9) + "\" width=\"12\" height=\"12\" fill=\"" + s.color + "\"/>";
        out += "<text x=\"" + num(x1 + 30) + "\" y=\"" + num(ly + 2) + "\">" + escape(s.label) + "</text>\n";
    }
    return out + "</svg>\n";
}

std::string layer_panels_svg(const std::string& title, const std::vector<LayerPanel>& panels, Vec2 min, Vec2 max) {
    const double size = 260, gap = 20;
    const double W = static_cast<double>(panels.size()) * (size + gap) + gap, H = size + 110;
    const double span = std::max(max.x - min.x, max.y - min.y);
    const Vec2 c{(min.x + max.x) / 2, (min.y + max.y) / 2};
    const Axis ax{c.x - span / 2, c.x + span / 2, false}, ay{c.y - span / 2, c.y + span / 2, false};
    std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" + num(H) +
                      "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    out += "<text x=\"" + num(gap) + "\" y=\"22\" font-size=\"14\">" + escape(title) + "</text>\n";
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const LayerPanel& p = panels[i];
        const double x0 = gap + static_cast<double>(i) * (size + gap);
        out += "<rect x=\"" + num(x0) + "\" y=\"40\" width=\"" + num(size) + "\" height=\"" + num(size) +
               "\" fill=\"#fafafa\" stroke=\"#999\"/>\n";
        std::string d;
        std::vector<std::vector<Vec2>> touch_lines;
        std::vector<Vec2> touch_points;
        if (p.layer) {
            for (const Region& r : p.layer->regions) {
                ring_path(d, r.outer, ax, ay, x0, size);
                for (const Ring& h : r.holes) ring_path(d, h, ax, ay, x0, size);
            }
            for (const Touch& t : p.layer->touches)
                (t.type == TouchType::point ? touch_points.push_back(t.points.front())
                                            : touch_lines.push_back(t.points));
        }
        if (p.exact) {
            const double spacing = span / 400;
            for (const testing::ExactRegion& r : p.exact->regions) {
                ring_path(d, r.outer.sample(spacing), ax, ay, x0, size);
                for (const testing::ExactHole& h : r.holes) ring_path(d, h.loop.sample(spacing), ax, ay, x0, size);
            }
            for (const testing::ExactTouch& t : p.exact->touches) {
                if (t.type == TouchType::point) touch_points.push_back(t.points.front());
                else if (t.curve) touch_lines.push_back(t.curve->sample(spacing)), touch_lines.back().push_back(touch_lines.back().front());
                else touch_lines.push_back(t.points);
            }
        }
        if (!d.empty()) out += "<path d=\"" + d + "\" fill=\"#9ecae1\" fill-rule=\"evenodd\" stroke=\"#08519c\" stroke-width=\"0.8\"/>\n";
        for (const std::vector<Vec2>& line : touch_lines) {
            std::string pts;
            for (Vec2 q : line) pts += num(ax.map(q.x, x0, x0 + size)) + "," + num(ay.map(q.y, 40 + size, 40)) + " ";
            out += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2.5\"/>\n";
        }
        for (Vec2 q : touch_points)
            out += "<circle cx=\"" + num(ax.map(q.x, x0, x0 + size)) + "\" cy=\"" + num(ay.map(q.y, 40 + size, 40)) +
                   "\" r=\"4\" fill=\"#d62728\"/>\n";
        out += "<text x=\"" + num(x0) + "\" y=\"" + num(size + 58) + "\" font-size=\"12\">" + escape(p.caption) + "</text>\n";
        const std::string first = utf8_prefix(p.detail, 48);
        std::string rest = p.detail.substr(first.size());
        if (rest.size() > 48) rest = utf8_prefix(rest, 45) + "...";
        out += "<text x=\"" + num(x0) + "\" y=\"" + num(size + 76) + "\">" + escape(first) + "</text>\n";
        out += "<text x=\"" + num(x0) + "\" y=\"" + num(size + 92) + "\">" + escape(rest) + "</text>\n";
    }
    return out + "</svg>\n";
}

}  // namespace lamina::compare
