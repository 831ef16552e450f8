// The comparison report's Markdown and SVG files (see report.hpp).
#include "bench/compare/runner/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "bench/compare/runner/svg_plot.hpp"

namespace lamina::compare {
namespace {

std::string f(double v, const char* format = "%.3g") {
    char b[48];
    std::snprintf(b, sizeof b, format, v);
    return b;
}

void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

std::string tol_label(Method m, double t) { return std::string(m == Method::tessellation ? "t=" : "τ=") + f(t, "%g"); }

struct Summary {
    int layers = 0, skipped = 0, with_topology_errors = 0, topology_errors = 0, touch_layers_wrong = 0;
    std::vector<double> hausdorff, area, ms;
    double max_hausdorff = 0, max_area = 0;
    double max_hausdorff_ordinary = 0;  // at the ordinary heights only: accuracy without topology changes
};

Summary summarize(const std::vector<Row>& rows, Method m, double t) {
    Summary s;
    for (const Row& r : rows) {
        if (r.method != m || r.tolerance != t) continue;
        if (r.skipped) { ++s.skipped; continue; }
        ++s.layers;
        s.topology_errors += static_cast<int>(r.topology_errors.size());
        if (!r.topology_errors.empty()) {
            ++s.with_topology_errors;
            if (r.kind != HeightKind::ordinary) ++s.touch_layers_wrong;
        }
        if (r.hausdorff >= 0) s.hausdorff.push_back(r.hausdorff), s.max_hausdorff = std::max(s.max_hausdorff, r.hausdorff);
        if (r.hausdorff >= 0 && r.kind == HeightKind::ordinary)
            s.max_hausdorff_ordinary = std::max(s.max_hausdorff_ordinary, r.hausdorff);
        s.area.push_back(r.area_error);
        s.max_area = std::max(s.max_area, r.area_error);
        s.ms.push_back(r.layer_ms);
    }
    return s;
}

std::vector<std::pair<Method, double>> columns(const Plan& plan) {
    std::vector<std::pair<Method, double>> out;
    for (double t : plan.chord_tolerances) out.emplace_back(Method::tessellation, t);
    for (double t : plan.point_tolerances) out.emplace_back(Method::point_based, t);
    return out;
}

void summary_table(std::ostringstream& md, const RunResult& r, const Plan& plan) {
    md << "| method | tolerance | layers | layers with topology errors | of them at/near touch heights | topology "
          "errors | median Hausdorff (mm) | max Hausdorff (mm) | median area error (mm²) | max area error (mm²) | "
          "median time per layer (ms) | skipped |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (auto [m, t] : columns(plan)) {
        const Summary s = summarize(r.rows, m, t);
        md << "| " << method_name(m) << " | " << tol_label(m, t) << " | " << s.layers << " | " << s.with_topology_errors
           << " | " << s.touch_layers_wrong << " | " << s.topology_errors << " | " << f(median(s.hausdorff)) << " | "
           << f(s.max_hausdorff) << " | " << f(median(s.area)) << " | " << f(s.max_area) << " | " << f(median(s.ms))
           << " | " << s.skipped << " |\n";
    }
}

void size_table(std::ostringstream& md, const RunResult& r, const Plan& plan) {
    md << "| model |";
    for (auto [m, t] : columns(plan)) md << " " << (m == Method::tessellation ? "triangles " : "tiny patches ") << tol_label(m, t) << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < columns(plan).size(); ++k) md << "---|";
    md << "\n";
    for (const std::string& model : plan.models) {
        md << "| " << model << " |";
        for (auto [m, t] : columns(plan))
            for (const Preparation& p : r.preparations)
                if (p.model == model && p.method == m && p.tolerance == t)
                    md << " " << p.elements << (m == Method::point_based ? " (" + std::to_string(p.bezier_patches) + " Bézier)" : "")
                       << ", " << f(p.prepare_ms) << " ms |";
        md << "\n";
    }
}

std::string cell(const Row& r) {
    if (r.skipped) return "skipped";
    std::string s = r.topology_errors.empty() ? "✓" : "✗" + std::to_string(r.topology_errors.size());
    return s + " " + (r.hausdorff < 0 ? std::string("–") : f(r.hausdorff, "%.2g"));
}

void model_tables(std::ostringstream& md, const RunResult& r, const Plan& plan) {
    for (const std::string& model : plan.models) {
        md << "\n### " << model << "\n\n| z | height | exact area (mm²) |";
        for (auto [m, t] : columns(plan)) md << " " << (m == Method::tessellation ? "tess " : "point ") << tol_label(m, t) << " |";
        md << "\n|---|---|---|";
        for (std::size_t k = 0; k < columns(plan).size(); ++k) md << "---|";
        md << "\n";
        std::map<double, std::vector<const Row*>> by_z;
        for (const Row& row : r.rows)
            if (row.model == model) by_z[row.z].push_back(&row);
        for (const auto& [z, rows] : by_z) {
            md << "| " << f(z, "%.4f") << " | " << height_kind_name(rows.front()->kind) << " | "
               << f(rows.front()->exact_area, "%.1f") << " |";
            for (auto [m, t] : columns(plan))
                for (const Row* row : rows)
                    if (row->method == m && row->tolerance == t) md << " " << cell(*row) << " |";
            md << "\n";
        }
    }
}

void error_list(std::ostringstream& md, const RunResult& r, Method m) {
    int n = 0;
    for (const Row& row : r.rows) {
        if (row.method != m || row.topology_errors.empty()) continue;
        ++n;
        md << "- " << row.model << " z=" << f(row.z, "%.4f") << " (" << height_kind_name(row.kind) << "), "
           << tol_label(m, row.tolerance) << ":";
        for (const std::string& e : row.topology_errors) md << " " << e << ";";
        md << "\n";
    }
    if (n == 0) md << "- none\n";
}

// One method's curve against tolerance: what = 0 max Hausdorff at the
// ordinary heights, 1 median
// time per layer, 2 percentage of layers with topology errors.
PlotSeries series(const RunResult& r, const Plan& plan, Method m, const std::string& color, int what) {
    PlotSeries s{method_name(m), color, {}};
    for (double t : m == Method::tessellation ? plan.chord_tolerances : plan.point_tolerances) {
        const Summary sum = summarize(r.rows, m, t);
        const double y = what == 0 ? sum.max_hausdorff_ordinary : what == 1 ? median(sum.ms)
                                   : 100.0 * sum.with_topology_errors / std::max(1, sum.layers);
        if (what == 2 || y > 0) s.points.emplace_back(t, y);  // log axes cannot show 0
    }
    return s;
}

void plots(std::ostringstream& md, const RunResult& r, const Plan& plan, const std::string& dir, const std::string& link) {
    const std::vector<std::pair<std::string, std::pair<PlotSpec, int>>> specs{
        {"error_vs_tolerance.svg", {{"Max Hausdorff error at the ordinary heights", "tolerance t or τ (mm)", "mm"}, 0}},
        {"topology_vs_tolerance.svg", {{"Layers with topology errors", "tolerance t or τ (mm)", "% of layers", false}, 2}},
        {"time_vs_tolerance.svg", {{"Median time per layer", "tolerance t or τ (mm)", "ms"}, 1}}};
    for (const auto& [file, spec] : specs) {
        write_file(dir + "/" + file, line_plot_svg(spec.first, {series(r, plan, Method::tessellation, "#e6550d", spec.second),
                                                                 series(r, plan, Method::point_based, "#3182bd", spec.second)}));
        md << "![" << spec.first.title << "](" << link << "/" << file << ")\n\n";
    }
}

const Row* find_row(const RunResult& r, const std::string& model, double z, Method m, double t) {
    for (const Row& row : r.rows)
        if (row.model == model && row.z == z && row.method == m && row.tolerance == t && !row.skipped) return &row;
    return nullptr;
}

void pictures(std::ostringstream& md, const RunResult& r, const std::string& dir, const std::string& link) {
    int n = 0;
    for (const auto& [model, exact] : r.exact_kept) {
        const Row* tess = find_row(r, model, exact.z, Method::tessellation, kPictureChord);
        const Row* point = find_row(r, model, exact.z, Method::point_based, kPicturePoint);
        if (!tess || !point || tess->topology_errors.size() == point->topology_errors.size()) continue;
        const Layer* tl = nullptr;
        const Layer* pl = nullptr;
        for (const KeptLayer& k : r.kept)
            if (k.model == model && k.z == exact.z) (k.method == Method::tessellation ? tl : pl) = &k.layer;
        if (!tl || !pl) continue;
        Vec2 lo{-25, -25}, hi{25, 25};
        if (model == "cylinder") lo = {-32, -32}, hi = {32, 32};
        auto caption = [](const char* what, const Row& row) {
            return std::string(what) + ": " + (row.topology_errors.empty() ? "topology right" : std::to_string(row.topology_errors.size()) + " topology error(s)");
        };
        const std::string file = model + "_z" + f(exact.z, "%.3f") + ".svg";
        write_file(dir + "/" + file,
                   layer_panels_svg(model + " at z = " + f(exact.z, "%.4f") + " (touch height)",
                                    {{"exact section", "", nullptr, &exact},
                                     {caption(("tessellation t=" + f(kPictureChord, "%g")).c_str(), *tess),
                                      tess->topology_errors.empty() ? "" : tess->topology_errors.front(), tl, nullptr},
                                     {caption(("point-based τ=" + f(kPicturePoint, "%g")).c_str(), *point),
                                      point->topology_errors.empty() ? "" : point->topology_errors.front(), pl, nullptr}},
                                    lo, hi));
        md << "![" << model << " z=" << f(exact.z, "%.4f") << "](" << link << "/" << file << ")\n\n";
        ++n;
    }
    if (n == 0) md << "At no touch height did the two pictured methods differ in their number of topology errors.\n\n";
}

}  // namespace

void write_report(const RunResult& result, const Plan& plan, const RunContext& context, const std::string& markdown_path,
                  const std::string& svg_dir, const std::string& svg_link) {
    std::filesystem::create_directories(svg_dir);
    for (const auto& entry : std::filesystem::directory_iterator(svg_dir))
        if (entry.path().extension() == ".svg") std::filesystem::remove(entry.path());
    std::ostringstream md;
    md << "# Point-based versus tessellation-based slicing\n\n"
       << "*Generated by `bench/compare/run` — do not edit by hand; every number below is the runner's.*\n\n"
       << "- Date of the run (UTC): " << context.date_utc << "\n- Command: `" << context.command << "`\n- Machine: "
       << context.machine << "\n- Wall time of the measurements: " << f(context.total_seconds, "%.1f") << " s\n\n"
       << "Every example model is sliced at its touch heights (where the plane touches the surface at a point, "
          "a line, a curve or a planar face), 1e-3 mm below and above them, and at ordinary heights, by two "
          "methods: the **tessellation** baseline (the model tessellated at chord tolerance t, then "
          "triangle–plane intersection, chaining by shared edge ids, gap closing, non-zero fill) and the "
          "**point-based** slicer at manufacturing tolerance τ. Each layer is compared with the exact analytic "
          "section (tests/core/slice/support/exact_sections) at the method's own tolerance: *topology errors* are "
          "wrong numbers of regions or holes, missing or spurious touch features (point, line, curve; the side "
          "of the material), a wrong planar flag or ring orientation; the Hausdorff error is the symmetric "
          "distance between the output rings and the exact curves; the area error is |output − exact| area. "
          "Times are single-threaded wall-clock times per layer (the tessellation's and patch index's "
          "preparation times are in the model-size table).\n\n"
       << "## Summary\n\n";
    summary_table(md, result, plan);
    md << "\nSkipped: point-based layers on or within 2 µm of a large planar face at τ below the coarsest "
          "τ (their cost grows as area/τ²); `bench/compare/run --full` slices them too.\n\n## Plots\n\n";
    plots(md, result, plan, svg_dir, svg_link);
    md << "## Model size and preparation\n\nTriangles of the tessellation (and the time to tessellate and weld) "
          "against the point-based slicer's tiny patches (and the time to build the patch index).\n\n";
    size_table(md, result, plan);
    md << "\n## Layers at the touch heights where the methods differ\n\nExact section, tessellation at t="
       << f(kPictureChord, "%g") << " and point-based at τ=" << f(kPicturePoint, "%g")
       << ". Blue: material regions; red: touch features.\n\n";
    pictures(md, result, svg_dir, svg_link);
    md << "## Per model\n\nEach cell: ✓ (topology right) or ✗n (n topology errors), then the symmetric Hausdorff "
          "error in mm (– when one of output and exact section is empty).\n";
    model_tables(md, result, plan);
    md << "\n## Topology errors of the point-based slicer\n\n";
    error_list(md, result, Method::point_based);
    md << "\n## Topology errors of the tessellation baseline\n\n<details><summary>All of them</summary>\n\n";
    error_list(md, result, Method::tessellation);
    md << "\n</details>\n\n## Other slicers and models\n\n" << context.external_slicers << "\n\n"
       << "The shared STEP models (shared/models/*.step) are not in this run: their exact oracle is "
          "OpenCASCADE's section (tests/daemon/cad_import), which the runner does not link yet.\n";
    write_file(markdown_path, md.str());
}

}  // namespace lamina::compare
