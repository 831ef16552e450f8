// `lamina inspect MODEL [--tolerance T] [--layer-height H] [--json]`: loads a
// model and reports what the slicer will see — bodies, faces (degrees,
// control-net size, orientation, trimming), bounds, the Bezier patch count,
// the tiny patch count of the patch index for τ and h (and how long building
// it took), and the warnings of the importers and of core/model/model_checks.hpp
// — as text or as one JSON object. A model that does not load is an InputError (exit 2, one line
// naming the body, face and field). Main thread.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/model/model_checks.hpp"
#include "core/nurbs/bezier_decomposition.hpp"
#include "core/slice/patch_index.hpp"
#include "core/slice/slice_settings.hpp"
#include "daemon/cli/command.hpp"
#include "daemon/common/arguments.hpp"
#include "daemon/common/model_loader.hpp"

namespace lamina::cli {
namespace {

constexpr const char* usage = "inspect MODEL [--tolerance T] [--layer-height H] [--json]";

struct FaceFacts {
    int degree_u, degree_v, rows, cols;
    bool reversed;
    std::size_t trim_loops;
    std::size_t bezier_patches;
};

struct Inspection {
    std::string source;
    Model model;
    SliceSettings settings;
    std::vector<std::vector<FaceFacts>> faces;  // [body][face]
    std::vector<Box3> body_bounds;
    Box3 bounds;
    std::size_t bezier_patches = 0;
    std::size_t tiny_patches = 0;
    Box3 index_bounds;  // of the tiny patches' control nets: tighter than the faces' nets
    double index_build_ms = 0;
    std::vector<ModelWarning> warnings;
};

Inspection inspect(const std::string& path, const SliceSettings& settings) {
    std::vector<std::string> import_warnings;
    Inspection result;
    result.source = path;
    result.settings = settings;
    result.model = load_model_file(path, &import_warnings, {settings.tolerance_mm});
    for (std::string& w : import_warnings) result.warnings.push_back({-1, -1, std::move(w)});
    for (const Body& body : result.model.bodies) {
        std::vector<FaceFacts>& facts = result.faces.emplace_back();
        for (const Face& face : body.faces) {
            const NurbsSurface& s = face.surface;
            const std::size_t patches = decompose_to_bezier(s).size();
            facts.push_back(
                {s.degree_u, s.degree_v, s.rows, s.cols, face.reversed, face.trim.size(), patches});
            result.bezier_patches += patches;
        }
        result.body_bounds.push_back(body_bounds(body));
    }
    result.bounds = model_bounds(result.model);
    for (ModelWarning& w : model_warnings(result.model)) result.warnings.push_back(std::move(w));
    const auto start = std::chrono::steady_clock::now();
    const PatchIndex index = PatchIndex::build(result.model, settings);
    result.index_build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    result.tiny_patches = index.tiny_patch_count(PatchIndex::count_limit_for_reports);
    result.index_bounds = index.bounds();
    return result;
}

std::string number(double value) {
    std::ostringstream out;
    out << std::setprecision(10) << value;
    return out.str();
}

std::string range_text(const Box3& box) {
    return "x [" + number(box.min.x) + ", " + number(box.max.x) + "]  y [" + number(box.min.y) +
           ", " + number(box.max.y) + "]  z [" + number(box.min.z) + ", " + number(box.max.z) + "]";
}

std::string plural(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

void print_text(const Inspection& in, std::ostream& out) {
    std::size_t face_count = 0;
    for (const Body& body : in.model.bodies) face_count += body.faces.size();
    out << "model " << in.source
        << " (units mm): " << plural(in.model.bodies.size(), "body", "bodies") << ", "
        << plural(face_count, "face", "faces") << "\n";
    for (std::size_t b = 0; b < in.model.bodies.size(); ++b) {
        out << "body " << b << " '" << in.model.bodies[b].name
            << "': " << plural(in.faces[b].size(), "face", "faces") << ", bounds "
            << range_text(in.body_bounds[b]) << "\n";
        for (std::size_t f = 0; f < in.faces[b].size(); ++f) {
            const FaceFacts& face = in.faces[b][f];
            out << "  face " << f << ": degree " << face.degree_u << "x" << face.degree_v
                << ", control net " << face.rows << "x" << face.cols << ", "
                << plural(face.bezier_patches, "Bezier patch", "Bezier patches") << ", "
                << (face.reversed ? "reversed" : "not reversed") << ", "
                << (face.trim_loops ? "trimmed (" + plural(face.trim_loops, "loop", "loops") + ")"
                                    : std::string("untrimmed"))
                << "\n";
        }
    }
    const Vec3 size = in.bounds.size();
    out << "bounds (control net): " << range_text(in.bounds) << "  size " << number(size.x) << " x "
        << number(size.y) << " x " << number(size.z) << " mm\n";
    out << "bounds (patch index): " << range_text(in.index_bounds) << "\n";
    out << "Bezier patches: " << in.bezier_patches << "\n";
    out << "tiny patches at tolerance " << number(in.settings.tolerance_mm) << " mm, layer height "
        << number(in.settings.layer_height_mm) << " mm: "
        << (in.tiny_patches >= PatchIndex::count_limit_for_reports ? "at least " : "") << in.tiny_patches
        << " (index built in "
        << std::fixed << std::setprecision(1) << in.index_build_ms << std::defaultfloat << " ms)\n";
    if (in.warnings.empty()) out << "warnings: none\n";
    for (const ModelWarning& w : in.warnings) out << "warning: " << w.message << "\n";
}

nlohmann::json box_json(const Box3& box) {
    return {{"min", {box.min.x, box.min.y, box.min.z}}, {"max", {box.max.x, box.max.y, box.max.z}}};
}

nlohmann::json to_json(const Inspection& in) {
    nlohmann::json bodies = nlohmann::json::array();
    for (std::size_t b = 0; b < in.model.bodies.size(); ++b) {
        nlohmann::json faces = nlohmann::json::array();
        for (const FaceFacts& face : in.faces[b]) {
            faces.push_back({{"degree", {face.degree_u, face.degree_v}},
                             {"control_net", {face.rows, face.cols}},
                             {"reversed", face.reversed},
                             {"trim_loops", face.trim_loops},
                             {"bezier_patches", face.bezier_patches}});
        }
        bodies.push_back({{"name", in.model.bodies[b].name},
                          {"faces", faces},
                          {"bounds", box_json(in.body_bounds[b])}});
    }
    nlohmann::json warnings = nlohmann::json::array();
    for (const ModelWarning& w : in.warnings)
        warnings.push_back({{"body", w.body}, {"face", w.face}, {"message", w.message}});
    return {{"source", in.source},
            {"units", "mm"},
            {"tolerance", in.settings.tolerance_mm},
            {"layer_height", in.settings.layer_height_mm},
            {"bodies", bodies},
            {"bounds", box_json(in.bounds)},
            {"index_bounds", box_json(in.index_bounds)},
            {"bezier_patches", in.bezier_patches},
            {"tiny_patches", in.tiny_patches},
            {"tiny_patches_counted_all", in.tiny_patches < PatchIndex::count_limit_for_reports},
            {"index_build_ms", in.index_build_ms},
            {"warnings", warnings}};
}

double positive(const Arguments& arguments, const std::string& name, double fallback) {
    const double value = arguments.number_or(name, fallback);
    if (!(value > 0)) throw UsageError(name + " must be greater than 0, not " + number(value));
    return value;
}

int run(const std::vector<std::string>& args) {
    Arguments arguments;
    arguments.value("--tolerance").value("--layer-height").flag("--json").flag("--help");
    arguments.parse(args);
    if (arguments.has("--help")) {
        std::cout << "usage: lamina " << usage << "\n\nReports bodies, faces, bounds, patch "
                  << "counts and warnings of a model (.json).\n";
        return 0;
    }
    if (arguments.positional().size() != 1) throw UsageError("give exactly one MODEL file");
    SliceSettings settings;
    settings.tolerance_mm = positive(arguments, "--tolerance", settings.tolerance_mm);
    settings.layer_height_mm = positive(arguments, "--layer-height", settings.layer_height_mm);
    const Inspection inspection = inspect(arguments.positional()[0], settings);
    if (arguments.has("--json")) {
        std::cout << to_json(inspection).dump(2) << "\n";
    } else {
        print_text(inspection, std::cout);
    }
    return 0;
}

const RegisterCommand registration{
    {"inspect", usage, "show a model's bodies, faces, bounds, patch counts and warnings", &run}};

}  // namespace
}  // namespace lamina::cli
