// `lamina slice MODEL [--layer-height H] [--tolerance T] [--at Z]... [--from Z0]
// [--to Z1] [--contours FILE] [--svg DIR] [--svg-cells]` (FORMATS.md): loads a
// model, builds its patch index, slices the layer sequence z = zmin + (i + ½)·h
// (or exactly the --at heights), limited to [Z0, Z1], and hands every layer to
// the outputs: the `lamina-layers` file (--contours), one SVG picture per layer
// (--svg, with the named cells when --svg-cells) and the whole job's G-code
// (-o FILE.gcode, through core/gcode/print_job.hpp with the printer and
// material profiles and --set KEY=VALUE overrides; the profile's layer height
// unless --layer-height is given). Prints each warning and one
// summary line (layers, regions, touches, warnings, time) on stderr.
// Exit status 0, or 2 with one line for bad usage or input (main.cpp).
// Main thread.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <optional>

#include "core/error.hpp"
#include "core/gcode/print_job.hpp"
#include "core/gcode/profile.hpp"
#include "core/gcode/setting_keys.hpp"
#include "core/slice/layer_json.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/layer_svg.hpp"
#include "core/slice/patch_index.hpp"
#include "daemon/cli/command.hpp"
#include "daemon/common/arguments.hpp"
#include "daemon/common/file_io.hpp"
#include "daemon/common/model_loader.hpp"
#include "daemon/common/profile_loader.hpp"

namespace lamina::cli {
namespace {

constexpr const char* usage =
    "slice MODEL [--layer-height H] [--tolerance T] [--at Z]... [--from Z0] [--to Z1] "
    "[--contours FILE] [--svg DIR] [--svg-cells] [-o FILE.gcode] [--profile NAME|FILE] "
    "[--material NAME|FILE] [--set KEY=VALUE]...";

// The user's range for τ (ALGORITHM.md "Terms").
constexpr double kMinTolerance = 0.005, kMaxTolerance = 0.2;

struct SliceRequest {
    std::string model_path;
    SliceSettings settings;
    std::vector<double> at;  // exact heights, in the order given; empty: the layer sequence
    std::optional<double> from, to;
    std::optional<std::string> contours_path;
    std::optional<std::string> svg_dir;
    bool svg_cells = false;
    std::optional<std::string> gcode_path;        // -o
    std::string printer_profile, material_profile;  // empty: the defaults
    std::map<std::string, std::string> overrides;   // --set, plus --layer-height
};

std::string number(double v) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

SliceRequest parse_request(const std::vector<std::string>& args) {
    Arguments a;
    a.value("--layer-height").value("--tolerance").repeated("--at").value("--from").value("--to");
    a.value("--contours").value("--svg").flag("--svg-cells");
    a.value("-o").value("--profile").value("--material").repeated("--set");
    a.parse(args);
    if (a.positional().size() != 1)
        throw UsageError("expected one MODEL file, got " + std::to_string(a.positional().size()));
    SliceRequest r;
    r.model_path = a.positional()[0];
    r.settings.tolerance_mm = a.number_or("--tolerance", r.settings.tolerance_mm);
    r.settings.layer_height_mm = a.number_or("--layer-height", r.settings.layer_height_mm);
    if (r.settings.tolerance_mm < kMinTolerance || r.settings.tolerance_mm > kMaxTolerance)
        throw UsageError("--tolerance: " + number(r.settings.tolerance_mm) + " mm is outside " +
                         number(kMinTolerance) + " ... " + number(kMaxTolerance) + " mm");
    // The range a print profile allows: a height of 1e-5 mm would ask for
    // millions of layers and seem to hang.
    const SettingKey& height = *find_setting_key("layer_height_mm");
    if (!(r.settings.layer_height_mm >= height.min && r.settings.layer_height_mm <= height.max))
        throw UsageError("--layer-height: " + number(r.settings.layer_height_mm) + " mm is outside " +
                         number(height.min) + " ... " + number(height.max) + " mm");
    for (const std::string& z : a.all("--at")) r.at.push_back(Arguments::parse_number(z, "--at"));
    r.from = a.number("--from");
    r.to = a.number("--to");
    if (r.from && r.to && *r.from > *r.to)
        throw UsageError("--from " + number(*r.from) + " is above --to " + number(*r.to));
    r.contours_path = a.get("--contours");
    r.svg_dir = a.get("--svg");
    r.svg_cells = a.has("--svg-cells");
    if (r.svg_cells && !r.svg_dir) throw UsageError("--svg-cells needs --svg DIR");
    r.gcode_path = a.get("-o");
    r.printer_profile = a.get_or("--profile", "");
    r.material_profile = a.get_or("--material", "");
    r.overrides = parse_overrides(a.all("--set"));
    if (!r.gcode_path && (a.has("--profile") || a.has("--material") || a.has("--set")))
        throw UsageError("--profile, --material and --set need -o FILE.gcode");
    if (r.gcode_path && (!r.at.empty() || r.from || r.to))
        throw UsageError("-o writes a whole print: it cannot be combined with --at, --from or --to");
    if (r.gcode_path && a.has("--layer-height"))
        r.overrides["layer_height_mm"] = a.get_or("--layer-height", "");
    return r;
}

std::vector<double> slicing_heights(const SliceRequest& r, const PatchIndex& index) {
    std::vector<double> all = r.at;
    if (all.empty() && !index.bounds().empty()) all = layer_heights(index.bounds(), r.settings);
    std::vector<double> kept;
    for (double z : all)
        if ((!r.from || z >= *r.from) && (!r.to || z <= *r.to)) kept.push_back(z);
    return kept;
}

// Receives each finished layer, in slicing order, with its cells when asked for.
using LayerOutput = std::function<void(std::size_t index, const Layer&, const SliceDiagnostics*)>;

struct Totals {
    std::size_t layers = 0, regions = 0, touches = 0, warnings = 0;
};

// The layer loop: one LayerSlicer (its buffers reused from layer to layer),
// every layer handed to every output as soon as it is sliced.
Totals slice_layers(const PatchIndex& index, const std::vector<double>& heights, const SliceSettings& settings,
                    bool want_cells, const std::vector<LayerOutput>& outputs) {
    Totals totals;
    LayerSlicer slicer(index, settings);
    for (std::size_t i = 0; i < heights.size(); ++i) {
        SliceDiagnostics cells;
        const Layer layer = slicer.slice(heights[i], want_cells ? &cells : nullptr);
        ++totals.layers;
        totals.regions += layer.regions.size();
        totals.touches += layer.touches.size();
        totals.warnings += layer.warnings.size();
        for (const std::string& w : layer.warnings) std::cerr << "lamina slice: warning: " << w << "\n";
        for (const LayerOutput& output : outputs) output(i, layer, want_cells ? &cells : nullptr);
    }
    return totals;
}

// "layer_0007_z1.5000.svg": sorted by name is sorted by slicing order.
std::string svg_file_name(std::size_t index, double z) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "layer_%04zu_z%.4f.svg", index, z);
    return buffer;
}

void make_directory(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw InputError("cannot create the directory '" + dir + "': " +
                         (ec ? ec.message() : std::string("a file of that name exists")));
}

int run(const std::vector<std::string>& args) {
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
        std::cout << "usage: lamina " << usage << "\n";
        return 0;
    }
    const auto start = std::chrono::steady_clock::now();
    SliceRequest request = parse_request(args);
    std::optional<PrintSettings> print_settings;
    if (request.gcode_path) {  // the profile decides the layer height
        print_settings = load_print_settings(request.printer_profile, request.material_profile, request.overrides);
        request.settings.layer_height_mm = print_settings->layer_height_mm;
    }
    std::vector<std::string> import_warnings;
    const Model model = load_model_file(request.model_path, &import_warnings, {request.settings.tolerance_mm});
    for (const std::string& w : import_warnings) std::cerr << "lamina slice: warning: " << w << "\n";
    const PatchIndex index = PatchIndex::build(model, request.settings);
    const std::vector<double> heights = slicing_heights(request, index);
    std::size_t own_warnings = 0;
    if (heights.empty() && request.at.empty() && !request.gcode_path && !index.bounds().empty() &&
        layer_heights(index.bounds(), request.settings).empty()) {
        std::cerr << "lamina slice: warning: the model is " << number(index.bounds().size().z)
                  << " mm tall, less than half a layer (" << number(request.settings.layer_height_mm)
                  << " mm): no layer cuts it (is it drawn in other units?)\n";
        ++own_warnings;
    }

    std::vector<LayerOutput> outputs;
    std::vector<Layer> kept_layers;  // for the contours file, written once at the end
    if (request.contours_path)
        outputs.push_back([&](std::size_t, const Layer& layer, const SliceDiagnostics*) { kept_layers.push_back(layer); });
    if (request.svg_dir) {
        make_directory(*request.svg_dir);
        SvgOptions svg;
        svg.tolerance_mm = request.settings.tolerance_mm;
        svg.title = std::filesystem::path(request.model_path).filename().string();
        outputs.push_back([&, svg](std::size_t i, const Layer& layer, const SliceDiagnostics* cells) {
            const std::string path = (std::filesystem::path(*request.svg_dir) / svg_file_name(i, layer.z)).string();
            write_file_atomically(path, layer_to_svg(layer, svg, cells));
        });
    }
    // G-code: the layers stream through the same PrintJob the daemon uses.
    std::optional<PrintJob> job;
    std::string gcode;
    std::size_t gcode_lines = 0;
    auto add_gcode = [&](const std::vector<std::string>& lines) {
        for (const std::string& line : lines) gcode += line + "\n";
        gcode_lines += lines.size();
    };
    if (request.gcode_path) {
        job.emplace(*print_settings, index.bounds());  // refuses a model that does not fit
        add_gcode(job->start_gcode());
        outputs.push_back([&](std::size_t, const Layer& layer, const SliceDiagnostics*) { add_gcode(job->push_layer(layer)); });
    }
    const Totals totals = slice_layers(index, heights, request.settings, request.svg_cells, outputs);
    if (job) {
        add_gcode(job->finish());
        write_file_atomically(*request.gcode_path, gcode);
        std::cerr << "lamina slice: wrote " << *request.gcode_path << ": " << gcode_lines << " lines, "
                  << gcode.size() << " bytes (printer " << print_settings->printer_name << ", material "
                  << print_settings->material_name << ")\n";
    }
    if (request.contours_path)
        write_file_atomically(*request.contours_path, write_layers_json(kept_layers, request.settings.tolerance_mm));

    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "lamina slice: " << request.model_path << ": " << totals.layers << " layers, " << totals.regions
              << " regions, " << totals.touches << " touches, " << totals.warnings + import_warnings.size() + own_warnings
              << " warnings, " << number(seconds) << " s (tolerance " << number(request.settings.tolerance_mm)
              << " mm, layer height " << number(request.settings.layer_height_mm) << " mm, " << index.bezier_patch_count()
              << " Bezier patches)\n";
    return 0;
}

const RegisterCommand registration{
    {"slice", usage, "slice a model into layers: contours (lamina-layers JSON) and SVG pictures", &run}};

}  // namespace
}  // namespace lamina::cli
