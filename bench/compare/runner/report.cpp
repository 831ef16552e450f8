// The comparison report's Markdown and SVG files (see report.hpp).
#include "bench/compare/runner/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bench/compare/runner/svg_plot.hpp"
#include "core/geometry/box.hpp"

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

bool is_external(Method m) { return m == Method::prusa_slicer || m == Method::cura_engine; }

std::string tol_label(Method m, double t) { return std::string(m == Method::point_based ? "τ=" : "t=") + f(t, "%g"); }

using ModelSet = std::set<std::string>;

struct Summary {
    int layers = 0, with_topology_errors = 0, topology_errors = 0, touch_layers_wrong = 0;
    std::vector<double> hausdorff, area, ms;
    double max_hausdorff = 0, max_area = 0;
    double max_hausdorff_ordinary = 0;  // at the ordinary heights only: accuracy without topology changes
};

Summary summarize(const std::vector<Row>& rows, Method m, double t, const ModelSet& models) {
    Summary s;
    for (const Row& r : rows) {
        if (r.method != m || r.tolerance != t || !models.count(r.model)) continue;
        ++s.layers;
        s.topology_errors += static_cast<int>(r.topology_errors.size());
        if (!r.topology_errors.empty()) {
            ++s.with_topology_errors;
            if (r.kind != HeightKind::ordinary && r.kind != HeightKind::slicer_layer) ++s.touch_layers_wrong;
        }
        if (r.hausdorff >= 0) s.hausdorff.push_back(r.hausdorff), s.max_hausdorff = std::max(s.max_hausdorff, r.hausdorff);
        if (r.hausdorff >= 0 && (r.kind == HeightKind::ordinary || r.kind == HeightKind::slicer_layer))
            s.max_hausdorff_ordinary = std::max(s.max_hausdorff_ordinary, r.hausdorff);
        s.area.push_back(r.area_error);
        s.max_area = std::max(s.max_area, r.area_error);
        s.ms.push_back(r.layer_ms);
    }
    return s;
}

// The (method, tolerance) columns that have rows, in a fixed order.
std::vector<std::pair<Method, double>> columns(const Plan& plan, const RunResult& r, bool with_external) {
    std::vector<std::pair<Method, double>> out;
    for (double t : plan.chord_tolerances) out.emplace_back(Method::tessellation, t);
    for (double t : plan.point_tolerances) out.emplace_back(Method::point_based, t);
    if (with_external)
        for (Method m : {Method::prusa_slicer, Method::cura_engine})
            for (double t : plan.chord_tolerances)
                if (std::any_of(r.rows.begin(), r.rows.end(), [&](const Row& row) { return row.method == m && row.tolerance == t; }))
                    out.emplace_back(m, t);
    return out;
}

void summary_table(std::ostringstream& md, const RunResult& r, const Plan& plan, const ModelSet& models) {
    md << "| method | tolerance | layers | layers with topology errors | of them at/near touch heights | topology "
          "errors | median Hausdorff (mm) | max Hausdorff (mm) | median area error (mm²) | max area error (mm²) | "
          "median CPU time per layer (ms) |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (auto [m, t] : columns(plan, r, true)) {
        const Summary s = summarize(r.rows, m, t, models);
        if (s.layers == 0) continue;
        md << "| " << method_name(m) << " | " << tol_label(m, t) << " | " << s.layers << " | " << s.with_topology_errors
           << " | " << (is_external(m) ? std::string("–") : std::to_string(s.touch_layers_wrong)) << " | "
           << s.topology_errors << " | " << f(median(s.hausdorff)) << " | " << f(s.max_hausdorff) << " | "
           << f(median(s.area)) << " | " << f(s.max_area) << " | " << f(median(s.ms)) << " |\n";
    }
}

void size_table(std::ostringstream& md, const RunResult& r, const Plan& plan, const std::vector<std::string>& models) {
    md << "| model |";
    const auto cols = columns(plan, r, false);
    for (auto [m, t] : cols) md << " " << (m == Method::tessellation ? "triangles " : "tiny patches ") << tol_label(m, t) << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < cols.size(); ++k) md << "---|";
    md << "\n";
    for (const std::string& model : models) {
        md << "| " << model << " |";
        for (auto [m, t] : cols) {
            std::string text = " – |";
            for (const Preparation& p : r.preparations)
                if (p.model == model && p.method == m && p.tolerance == t) {
                    std::ostringstream c;
                    c << " " << p.elements;
                    if (m == Method::point_based) c << " (" << p.bezier_patches << " Bézier)";
                    c << ", " << f(p.prepare_ms) << " ms |";
                    text = c.str();
                }
            md << text;
        }
        md << "\n";
    }
}

std::string cell(const Row& r) {
    std::ostringstream c;
    if (r.topology_errors.empty()) c << "✓";
    else c << "✗" << r.topology_errors.size();
    c << " " << (r.hausdorff < 0 ? std::string("–") : f(r.hausdorff, "%.2g"));
    return c.str();
}

void model_tables(std::ostringstream& md, const RunResult& r, const Plan& plan, const std::vector<std::string>& models) {
    const auto cols = columns(plan, r, false);
    for (const std::string& model : models) {
        md << "\n### " << model << "\n\n| z | height | exact area (mm²) |";
        for (auto [m, t] : cols) md << " " << (m == Method::tessellation ? "tess " : "point ") << tol_label(m, t) << " |";
        md << "\n|---|---|---|";
        for (std::size_t k = 0; k < cols.size(); ++k) md << "---|";
        md << "\n";
        std::map<double, std::vector<const Row*>> by_z;
        for (const Row& row : r.rows)
            if (row.model == model && !is_external(row.method)) by_z[row.z].push_back(&row);
        for (const auto& [z, rows] : by_z) {
            md << "| " << f(z, "%.4f") << " | " << height_kind_name(rows.front()->kind) << " | "
               << f(rows.front()->exact_area, "%.1f") << " |";
            for (auto [m, t] : cols) {
                std::string text = " – |";
                for (const Row* row : rows)
                    if (row->method == m && row->tolerance == t) {
                        std::ostringstream c;
                        c << " " << cell(*row) << " |";
                        text = c.str();
                    }
                md << text;
            }
            md << "\n";
        }
    }
}

void external_table(std::ostringstream& md, const RunResult& r) {
    md << "| model | slicer | STL t | triangles | process wall time (s) | process CPU time (s) | layers | scored "
          "layers | with topology errors | median Hausdorff (mm) | max Hausdorff (mm) |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ExternalRun& run : r.external) {
        md << "| " << run.model << " | " << method_name(run.method) << " | " << f(run.tolerance, "%g") << " | "
           << run.triangles << " | " << f(run.wall_s, "%.2f") << " | " << f(run.cpu_s, "%.2f") << " | ";
        if (!run.ok) {
            md << "failed: " << run.failure << " | – | – | – | – |\n";
            continue;
        }
        Summary s = summarize(r.rows, run.method, run.tolerance, {run.model});
        md << run.layers << " | " << run.scored_layers << " | " << s.with_topology_errors << " | "
           << f(median(s.hausdorff)) << " | " << f(s.max_hausdorff) << " |\n";
    }
}

void error_list(std::ostringstream& md, const RunResult& r, Method m, const ModelSet& models) {
    int n = 0;
    for (const Row& row : r.rows) {
        if (row.method != m || row.topology_errors.empty() || !models.count(row.model)) continue;
        ++n;
        md << "- " << row.model << " z=" << f(row.z, "%.4f") << " (" << height_kind_name(row.kind) << "), "
           << tol_label(m, row.tolerance) << ":";
        for (const std::string& e : row.topology_errors) md << " " << e << ";";
        md << "\n";
    }
    if (n == 0) md << "- none\n";
}

// One method's curve against tolerance: what = 0 max Hausdorff at the
// ordinary heights, 1 median CPU time per layer, 2 percentage of layers
// with topology errors.
PlotSeries series(const RunResult& r, const Plan& plan, Method m, const std::string& color, int what, const ModelSet& models) {
    PlotSeries s{method_name(m), color, {}};
    for (double t : m == Method::point_based ? plan.point_tolerances : plan.chord_tolerances) {
        const Summary sum = summarize(r.rows, m, t, models);
        if (sum.layers == 0) continue;
        const double y = what == 0 ? sum.max_hausdorff_ordinary : what == 1 ? median(sum.ms)
                                   : 100.0 * sum.with_topology_errors / std::max(1, sum.layers);
        if (what == 2 || y > 0) s.points.emplace_back(t, y);  // log axes cannot show 0
    }
    return s;
}

void plots(std::ostringstream& md, const RunResult& r, const Plan& plan, const ModelSet& models,
           const std::string& prefix, const std::string& dir, const std::string& link) {
    const std::vector<std::pair<std::string, std::pair<PlotSpec, int>>> specs{
        {"error_vs_tolerance.svg", {{"Max Hausdorff error at the ordinary heights", "tolerance t or τ (mm)", "mm"}, 0}},
        {"topology_vs_tolerance.svg", {{"Layers with topology errors", "tolerance t or τ (mm)", "% of layers", false}, 2}},
        {"time_vs_tolerance.svg", {{"Median CPU time per layer", "tolerance t or τ (mm)", "ms"}, 1}}};
    const std::vector<std::pair<Method, std::string>> methods{{Method::tessellation, "#e6550d"},
                                                              {Method::point_based, "#3182bd"},
                                                              {Method::prusa_slicer, "#31a354"},
                                                              {Method::cura_engine, "#756bb1"}};
    for (const auto& [file, spec] : specs) {
        std::vector<PlotSeries> all;
        for (const auto& [m, color] : methods) {
            PlotSeries s = series(r, plan, m, color, spec.second, models);
            if (!s.points.empty()) all.push_back(std::move(s));
        }
        write_file(dir + "/" + prefix + file, line_plot_svg(spec.first, all));
        md << "![" << spec.first.title << "](" << link << "/" << prefix << file << ")\n\n";
    }
}

const Row* find_row(const RunResult& r, const std::string& model, double z, Method m, double t) {
    for (const Row& row : r.rows)
        if (row.model == model && row.z == z && row.method == m && row.tolerance == t) return &row;
    return nullptr;
}

// The square window of the pictures: the exact section's extent with a margin.
std::pair<Vec2, Vec2> window_of(const testing::ExactSection& exact, const Layer* a, const Layer* b) {
    Box2 box;
    for (const testing::ExactRegion& region : exact.regions)
        for (Vec2 p : region.outer.sample(region.outer.length() / 64 + 1e-9)) box.add(p);
    for (const Layer* layer : {a, b})
        for (const Region& region : layer->regions)
            for (Vec2 p : region.outer) box.add(p);
    for (const testing::ExactTouch& t : exact.touches)
        for (Vec2 p : t.points) box.add(p);
    if (box.empty()) return {{-25, -25}, {25, 25}};
    const double margin = 0.06 * std::max({box.max.x - box.min.x, box.max.y - box.min.y, 1.0});
    return {{box.min.x - margin, box.min.y - margin}, {box.max.x + margin, box.max.y + margin}};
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
        const auto [lo, hi] = window_of(exact, tl, pl);
        auto caption = [](const std::string& what, const Row& row) {
            return what + ": " + (row.topology_errors.empty() ? "topology right" : std::to_string(row.topology_errors.size()) + " topology error(s)");
        };
        std::string stem = model;
        std::replace_if(stem.begin(), stem.end(), [](char c) { return c == '.' || c == ' '; }, '_');
        const std::string file = stem + "_z" + f(exact.z, "%.3f") + ".svg";
        write_file(dir + "/" + file,
                   layer_panels_svg(model + " at z = " + f(exact.z, "%.4f") + " (touch height)",
                                    {{"exact section", "", nullptr, &exact},
                                     {caption("tessellation t=" + f(kPictureChord, "%g"), *tess),
                                      tess->topology_errors.empty() ? "" : tess->topology_errors.front(), tl, nullptr},
                                     {caption("point-based τ=" + f(kPicturePoint, "%g"), *point),
                                      point->topology_errors.empty() ? "" : point->topology_errors.front(), pl, nullptr}},
                                    lo, hi));
        md << "![" << model << " z=" << f(exact.z, "%.4f") << "](" << link << "/" << file << ")\n\n";
        ++n;
    }
    if (n == 0) md << "At no touch height did the two pictured methods differ in their number of topology errors.\n\n";
}

// Where the runner's CPU time went: per model and stage (summed over the
// methods and tolerances), the other slicers' processes as a stage of their own.
void cost_table(std::ostringstream& md, const RunResult& r, const std::vector<std::string>& models) {
    const std::vector<std::string> stages{"exact sections", "import", "prepare", "slice", "score", "other slicers"};
    std::map<std::string, std::map<std::string, double>> ms;
    std::map<std::string, double> process_ms;
    for (const Cost& c : r.costs) ms[c.model][c.stage] += c.cpu_ms;
    for (const ExternalRun& e : r.external) process_ms[e.model] += 1e3 * e.cpu_s;
    md << "CPU seconds of the runner's threads per model and stage (summed over methods and tolerances; "
          "*prepare*: tessellation or patch index; *score*: comparison with the exact section, Hausdorff "
          "included; *other slicers*: their STL files, reading and scoring their G-code) and of the other "
          "slicers' processes.\n\n| model |";
    for (const std::string& stage : stages) md << " " << stage << " |";
    md << " other slicers' processes | total |\n|---|";
    for (std::size_t k = 0; k <= stages.size() + 1; ++k) md << "---|";
    md << "\n";
    std::map<std::string, double> column;
    for (const std::string& model : models) {
        double total = process_ms[model];
        md << "| " << model << " |";
        for (const std::string& stage : stages) {
            const double v = ms[model][stage];
            total += v, column[stage] += v;
            md << " " << f(v / 1e3, "%.1f") << " |";
        }
        column["process"] += process_ms[model];
        md << " " << f(process_ms[model] / 1e3, "%.1f") << " | " << f(total / 1e3, "%.1f") << " |\n";
    }
    double total = column["process"];
    md << "| **all** |";
    for (const std::string& stage : stages) total += column[stage], md << " " << f(column[stage] / 1e3, "%.1f") << " |";
    md << " " << f(column["process"] / 1e3, "%.1f") << " | " << f(total / 1e3, "%.1f") << " |\n";
}

void header(std::ostringstream& md, const RunContext& context) {
    md << "# Point-based versus tessellation-based slicing\n\n"
       << "*Generated by `bench/compare/run` — do not edit by hand; every number below is the runner's.*\n\n"
       << "- Date of the run (UTC): " << context.date_utc << "\n- Command: `" << context.command << "`\n- Machine: "
       << context.machine << "\n- Wall time of the measurements: " << f(context.total_seconds, "%.1f") << " s on "
       << context.jobs << " worker thread(s); CPU time: " << f(context.cpu_seconds, "%.1f")
       << " s in bench_compare and " << f(context.child_cpu_seconds, "%.1f")
       << " s in the other slicers' processes; load average " << context.load_at_end
       << " at the end (the wall time is what the other users of the machine left of it)\n\n"
       << "Every model is sliced at its touch heights, 1e-3 mm below and above them, and at ordinary heights, by "
          "two methods: the **tessellation** baseline (the model tessellated at chord tolerance t, then "
          "triangle–plane intersection, chaining by shared edge ids, gap closing, non-zero fill) and the "
          "**point-based** slicer at manufacturing tolerance τ. Each layer is compared with the exact section at "
          "the method's own tolerance. *Topology errors* are wrong numbers of regions or holes, missing or "
          "spurious regions, a wrong planar flag or ring orientation and, for the example models, missing or "
          "spurious touch features (point, line, curve; the side of the material); the Hausdorff error is the "
          "symmetric distance between the output rings and the exact curves (within a tenth of the tolerance: "
          "every vertex, and the edges between by branch and bound, against a box tree of the other side's "
          "segments); the area error is |output − exact| "
          "area. Times are the CPU time of the slicing thread per layer (the machine is shared, so wall-clock "
          "times would measure the other users); preparation times (tessellation, patch index) are in the "
          "model-size tables.\n\n"
       << "- **Example models** (" << context.example_models.size()
       << "): the built-in exact NURBS solids; the exact answer is the analytic oracle "
          "(tests/core/slice/support/exact_sections), touch heights are where the plane touches the surface at a "
          "point, a line, a curve or a planar face; the tessellation is Lamina's own (core/mesh).\n"
       << "- **Shared STEP models** (" << context.step_models.size()
       << "): imported by Lamina's STEP importer (daemon/cad_import) for the point-based slicer (once per model, "
          "trim loops within a tenth of the finest τ, so within a tenth of every τ) and meshed by "
          "OpenCASCADE's BRepMesh (chord deflection t, angular deflection 0.5 rad) for the baseline; the exact "
          "answer is OpenCASCADE's plane section (BRepAlgoAPI_Section, the intersection lines as it walks them "
          "rather than its B-spline approximation of them, discretised within 1e-4 mm, filled per "
          "solid and united over solids; at a planar face's height the closure of the section, with the regions "
          "holding the face flagged planar). Touch heights are the heights of the horizontal planar faces (at "
          "most six per model, evenly spread); touch features are not scored, since a polygon section has none. At "
          "a planar height, pieces of the closure smaller than 0.01 mm² that hold no planar face (a pole of a "
          "curved face touching the plane) are left out, and exact regions and holes thinner than the tolerance "
          "may be missing from a layer (the analytic oracle's rule too). "
       << context.step_note << "\n\n";
}

ModelSet set_of(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

void part(std::ostringstream& md, const RunResult& result, const Plan& plan, const std::vector<std::string>& models,
          const std::string& title, const std::string& prefix, const std::string& svg_dir, const std::string& svg_link) {
    if (models.empty()) return;
    md << "## " << title << ": summary\n\n";
    summary_table(md, result, plan, set_of(models));
    md << "\n";
    plots(md, result, plan, set_of(models), prefix, svg_dir, svg_link);
    md << "### " << title << ": model size and preparation\n\nTriangles of the tessellation (and the CPU time to "
          "tessellate and weld) against the point-based slicer's tiny patches (and the CPU time to import and "
          "build the patch index).\n\n";
    size_table(md, result, plan, models);
    md << "\n";
}

}  // namespace

void write_report(const RunResult& result, const Plan& plan, const RunContext& context, const std::string& markdown_path,
                  const std::string& svg_dir, const std::string& svg_link) {
    std::filesystem::create_directories(svg_dir);
    for (const auto& entry : std::filesystem::directory_iterator(svg_dir))
        if (entry.path().extension() == ".svg") std::filesystem::remove(entry.path());
    std::ostringstream md;
    header(md, context);
    for (const std::string& failure : context.failures) md << "- **Not run**: " << failure << "\n";
    if (!context.failures.empty()) md << "\n";
    part(md, result, plan, context.example_models, "Example models", "", svg_dir, svg_link);
    part(md, result, plan, context.step_models, "Shared STEP models", "step_", svg_dir, svg_link);
    md << "## Other slicers\n\n" << context.external_slicers << "\n";
    if (!result.external.empty()) {
        md << "Each ran on the STL file of the tessellation at each t (the same triangles as the baseline) with "
           << context.external_settings << ". The whole process is timed (its wall time and its own CPU time); "
              "the CPU time per layer in the summaries is the process's CPU time over its layers. Their layers "
              "are read back from the G-code: the outer walls of each layer, filled even-odd and offset outwards "
              "by half the 0.4 mm line width, rebuild the slice contour, which is scored against the exact section "
              "at the layer's slicing plane (the middle of the layer; at most 12 layers per run, evenly spread, the first layer "
              "left out). The rebuilt contour includes their path generation (simplification, seam gaps, walls "
              "that cannot be printed in features thinner than a line), so their Hausdorff error is an upper "
              "bound on their slicing error; the region and hole counts are exact. Touch heights cannot be asked "
              "of them: they slice at the middle of each layer.\n\n";
        external_table(md, result);
        md << "\n";
    }
    md << "## Layers at the touch heights where the methods differ\n\nExact section, tessellation at t="
       << f(kPictureChord, "%g") << " and point-based at τ=" << f(kPicturePoint, "%g")
       << ". Blue: material regions; red: touch features.\n\n";
    pictures(md, result, svg_dir, svg_link);
    std::vector<std::string> all = context.example_models;
    all.insert(all.end(), context.step_models.begin(), context.step_models.end());
    md << "## Per model\n\nEach cell: ✓ (topology right) or ✗n (n topology errors), then the symmetric Hausdorff "
          "error in mm (– when one of output and exact section is empty).\n";
    model_tables(md, result, plan, all);
    md << "\n## Where the runner's time went\n\n";
    cost_table(md, result, all);
    md << "\n## Topology errors of the point-based slicer\n\n";
    error_list(md, result, Method::point_based, set_of(all));
    md << "\n## Topology errors of the tessellation baseline\n\n<details><summary>All of them</summary>\n\n";
    error_list(md, result, Method::tessellation, set_of(all));
    md << "\n</details>\n";
    for (Method m : {Method::prusa_slicer, Method::cura_engine}) {
        if (std::none_of(result.rows.begin(), result.rows.end(), [m](const Row& row) { return row.method == m; })) continue;
        md << "\n## Topology errors of " << method_name(m) << "\n\n<details><summary>All of them</summary>\n\n";
        error_list(md, result, m, set_of(all));
        md << "\n</details>\n";
    }
    write_file(markdown_path, md.str());
}

}  // namespace lamina::compare
