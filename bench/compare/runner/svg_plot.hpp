// Small SVG writers for the comparison report: a line plot with logarithmic
// axes (error or time against tolerance, one series per method) and a row
// of layer pictures (the exact section beside the slicers' layers). Written
// by hand: text in, text out.
#pragma once

#include <string>
#include <vector>

#include "core/slice/layer.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::compare {

struct PlotSeries {
    std::string label;
    std::string color;
    std::vector<std::pair<double, double>> points;  // (x, y), both > 0 for log axes
};

struct PlotSpec {
    std::string title, x_label, y_label;
    bool log_y = true;
};

std::string line_plot_svg(const PlotSpec& spec, const std::vector<PlotSeries>& series);

struct LayerPanel {
    std::string caption;        // first line under the picture
    std::string detail;         // second line (e.g. the first topology error)
    const Layer* layer = nullptr;                   // a slicer's layer, or
    const testing::ExactSection* exact = nullptr;   // the exact section
};

// Panels side by side over the same xy window [min, max]².
std::string layer_panels_svg(const std::string& title, const std::vector<LayerPanel>& panels, Vec2 min, Vec2 max);

}  // namespace lamina::compare
