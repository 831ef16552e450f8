// Running the comparison plan (see comparison_run.hpp).
#include "bench/compare/lib/comparison_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bench/compare/lib/layer_score.hpp"
#include "bench/compare/lib/triangle_slicer.hpp"
#include "core/mesh/tessellation.hpp"
#include "core/model/examples.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"

namespace lamina::compare {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Height {
    double z;
    HeightKind kind;
};

std::vector<Height> heights_of(testing::SolidKind solid) {
    std::vector<Height> out;
    for (double s : testing::special_heights(solid)) {
        out.push_back({s - 1e-3, HeightKind::below});
        out.push_back({s, HeightKind::touch});
        out.push_back({s + 1e-3, HeightKind::above});
    }
    for (double z : testing::ordinary_heights(solid)) out.push_back({z, HeightKind::ordinary});
    std::sort(out.begin(), out.end(), [](const Height& a, const Height& b) { return a.z < b.z; });
    return out;
}

bool near_planar_face(testing::SolidKind solid, double z) {
    for (double s : testing::special_heights(solid))
        if (testing::is_planar_height(solid, s) && std::abs(z - s) <= 2e-3) return true;
    return false;
}

Row blank_row(const std::string& model, Method method, double tolerance, const Height& h) {
    Row row;
    row.model = model;
    row.method = method;
    row.tolerance = tolerance;
    row.z = h.z;
    row.kind = h.kind;
    return row;
}

Row scored_row(const std::string& model, Method method, double tolerance, const Height& h, const Layer& layer,
               const testing::ExactSection& exact, double ms) {
    const LayerScore score = score_layer(layer, exact, tolerance);
    Row row = blank_row(model, method, tolerance, h);
    row.topology_errors = score.topology_errors;
    row.hausdorff = score.hausdorff;
    row.area_error = score.area_error;
    row.exact_area = score.exact_area;
    row.layer_ms = ms;
    return row;
}

void run_tessellation(const std::string& name, testing::SolidKind solid, const Model& model, double t,
                      RunResult& result, bool verbose) {
    const auto t0 = Clock::now();
    const Tessellation mesh = tessellate(model, t);
    const TriangleSlicer slicer(mesh.triangles, std::max(4 * t, 0.05));
    result.preparations.push_back({name, Method::tessellation, t, slicer.triangle_count(), 0, ms_since(t0)});
    for (const Height& h : heights_of(solid)) {
        const auto t1 = Clock::now();
        Layer layer = slicer.slice(h.z);
        const double ms = ms_since(t1);
        const testing::ExactSection exact = testing::exact_section(solid, h.z);
        result.rows.push_back(scored_row(name, Method::tessellation, t, h, layer, exact, ms));
        if (h.kind == HeightKind::touch && t == kPictureChord)
            result.kept.push_back({name, h.z, Method::tessellation, t, std::move(layer)});
    }
    if (verbose) std::fprintf(stderr, "  %s tessellation t=%g: %zu triangles\n", name.c_str(), t, slicer.triangle_count());
}

void run_point_based(const std::string& name, testing::SolidKind solid, const Model& model, double tau,
                     const Plan& plan, RunResult& result, bool verbose) {
    const SliceSettings settings{tau, 0.2};
    const auto t0 = Clock::now();
    const PatchIndex index = PatchIndex::build(model, settings);
    result.preparations.push_back(
        {name, Method::point_based, tau, index.tiny_patch_count(), index.bezier_patch_count(), ms_since(t0)});
    LayerSlicer slicer(index, settings);
    const double coarsest = *std::max_element(plan.point_tolerances.begin(), plan.point_tolerances.end());
    for (const Height& h : heights_of(solid)) {
        if (!plan.full && tau < coarsest && near_planar_face(solid, h.z)) {
            Row row = blank_row(name, Method::point_based, tau, h);
            row.skipped = true;
            result.rows.push_back(row);
            continue;
        }
        const auto t1 = Clock::now();
        Layer layer = slicer.slice(h.z);
        const double ms = ms_since(t1);
        const testing::ExactSection exact = testing::exact_section(solid, h.z);
        result.rows.push_back(scored_row(name, Method::point_based, tau, h, layer, exact, ms));
        if (verbose && !result.rows.back().topology_errors.empty())
            std::fprintf(stderr, "  %s point-based tau=%g z=%g: %s\n", name.c_str(), tau, h.z,
                         result.rows.back().topology_errors.front().c_str());
        if (h.kind == HeightKind::touch && tau == kPicturePoint)
            result.kept.push_back({name, h.z, Method::point_based, tau, std::move(layer)});
    }
    if (verbose) std::fprintf(stderr, "  %s point-based tau=%g: %zu tiny patches\n", name.c_str(), tau,
                              index.tiny_patch_count());
}

}  // namespace

const char* method_name(Method m) { return m == Method::tessellation ? "tessellation" : "point-based"; }

const char* height_kind_name(HeightKind k) {
    switch (k) {
        case HeightKind::touch: return "touch";
        case HeightKind::below: return "touch − 1e-3";
        case HeightKind::above: return "touch + 1e-3";
        case HeightKind::ordinary: return "ordinary";
    }
    return "";
}

std::optional<testing::SolidKind> oracle_solid(const std::string& name) {
    using testing::SolidKind;
    if (name == "sphere") return SolidKind::sphere;
    if (name == "torus") return SolidKind::torus;
    if (name == "cone") return SolidKind::cone;
    if (name == "cylinder") return SolidKind::cylinder;
    if (name == "box") return SolidKind::box;
    if (name == "stepped") return SolidKind::stepped_two_bodies;
    if (name == "stepped_one_body") return SolidKind::stepped_one_body;
    if (name == "two_spheres") return SolidKind::two_spheres;
    if (name == "hollow_sphere") return SolidKind::hollow_sphere;
    return std::nullopt;
}

RunResult run_comparison(const Plan& plan, bool verbose) {
    RunResult result;
    for (const std::string& name : plan.models) {
        const std::optional<testing::SolidKind> solid = oracle_solid(name);
        if (!solid) continue;
        if (verbose) std::fprintf(stderr, "%s\n", name.c_str());
        const Model model = example_model(name);
        for (double t : plan.chord_tolerances) run_tessellation(name, *solid, model, t, result, verbose);
        for (double tau : plan.point_tolerances) run_point_based(name, *solid, model, tau, plan, result, verbose);
        for (double s : testing::special_heights(*solid))
            result.exact_kept.emplace_back(name, testing::exact_section(*solid, s));
    }
    return result;
}

}  // namespace lamina::compare
