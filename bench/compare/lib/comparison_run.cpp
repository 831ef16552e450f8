// Running the comparison plan (see comparison_run.hpp).
#include "bench/compare/lib/comparison_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/compare/lib/cpu_clock.hpp"
#include "bench/compare/lib/layer_sweep.hpp"
#include "bench/compare/lib/triangle_slicer.hpp"
#include "core/mesh/tessellation.hpp"
#include "core/model/examples.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"

namespace lamina::compare {
namespace {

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

// The model's heights with their exact sections, computed once for every cell.
struct ModelHeights {
    testing::SolidKind solid;
    std::vector<Height> heights;
    std::vector<testing::ExactSection> exact;
};

LayerScore score(const Layer& layer, const testing::ExactSection& exact, double tolerance) {
    return score_layer(layer, exact, tolerance);
}

void run_tessellation(const std::string& name, const ModelHeights& m, const Model& model, double t, const Plan& plan,
                      RunResult& result, bool verbose) {
    const double t0 = thread_cpu_ms();
    const Tessellation mesh = tessellate(model, t);
    const TriangleSlicer slicer(mesh.triangles, std::max(4 * t, 0.05));
    const double prepare_ms = thread_cpu_ms() - t0;
    result.preparations.push_back({name, Method::tessellation, t, slicer.triangle_count(), 0, prepare_ms});
    result.costs.push_back({name, "prepare", Method::tessellation, t, prepare_ms});
    sweep_heights({name, Method::tessellation, t, verbose}, m.heights, m.exact,
                  [&slicer](double z) { return slicer.slice(z); }, score, result);
    if (verbose) std::fprintf(stderr, "  %s tessellation t=%g: %zu triangles\n", name.c_str(), t, slicer.triangle_count());
    if (plan.external) {
        const testing::SolidKind solid = m.solid;
        const LayerScorer scorer = [solid](const Layer& layer, double tolerance) {
            return score_layer(layer, testing::exact_section(solid, layer.z), tolerance);
        };
        const double t1 = thread_cpu_ms();
        plan.external(name, t, mesh.triangles, scorer, result);
        result.costs.push_back({name, "other slicers", Method::tessellation, t, thread_cpu_ms() - t1});
    }
}

void run_point_based(const std::string& name, const ModelHeights& m, const Model& model, double tau,
                     RunResult& result, bool verbose) {
    const SliceSettings settings{tau, 0.2};
    const double t0 = thread_cpu_ms();
    const PatchIndex index = PatchIndex::build(model, settings);
    const double prepare_ms = thread_cpu_ms() - t0;
    result.preparations.push_back(
        {name, Method::point_based, tau, index.tiny_patch_count(), index.bezier_patch_count(), prepare_ms});
    result.costs.push_back({name, "prepare", Method::point_based, tau, prepare_ms});
    LayerSlicer slicer(index, settings);
    sweep_heights({name, Method::point_based, tau, verbose}, m.heights, m.exact,
                  [&slicer](double z) { return slicer.slice(z); }, score, result);
    if (verbose) std::fprintf(stderr, "  %s point-based tau=%g: %zu tiny patches\n", name.c_str(), tau,
                              index.tiny_patch_count());
}

template <typename T>
void move_into(std::vector<T>& to, std::vector<T>& from) {
    to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}

}  // namespace

void RunResult::append(RunResult other) {
    move_into(rows, other.rows);
    move_into(preparations, other.preparations);
    move_into(external, other.external);
    move_into(costs, other.costs);
    move_into(kept, other.kept);
    move_into(exact_kept, other.exact_kept);
}

const char* method_name(Method m) {
    switch (m) {
        case Method::tessellation: return "tessellation";
        case Method::point_based: return "point-based";
        case Method::prusa_slicer: return "PrusaSlicer";
        case Method::cura_engine: return "CuraEngine";
    }
    return "";
}

const char* height_kind_name(HeightKind k) {
    switch (k) {
        case HeightKind::touch: return "touch";
        case HeightKind::below: return "touch − 1e-3";
        case HeightKind::above: return "touch + 1e-3";
        case HeightKind::ordinary: return "ordinary";
        case HeightKind::slicer_layer: return "the slicer's layer";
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

RunResult run_model(const Plan& plan, const std::string& name, bool verbose) {
    RunResult result;
    const std::optional<testing::SolidKind> solid = oracle_solid(name);
    if (!solid) return result;
    if (verbose) std::fprintf(stderr, "%s\n", name.c_str());
    const Model model = example_model(name);
    const double t0 = thread_cpu_ms();
    ModelHeights m{*solid, heights_of(*solid), {}};
    for (const Height& h : m.heights) m.exact.push_back(testing::exact_section(*solid, h.z));
    result.costs.push_back({name, "exact sections", Method::tessellation, 0, thread_cpu_ms() - t0});
    for (double t : plan.chord_tolerances) run_tessellation(name, m, model, t, plan, result, verbose);
    for (double tau : plan.point_tolerances) run_point_based(name, m, model, tau, result, verbose);
    for (std::size_t k = 0; k < m.heights.size(); ++k)
        if (m.heights[k].kind == HeightKind::touch) result.exact_kept.emplace_back(name, m.exact[k]);
    return result;
}

RunResult run_comparison(const Plan& plan, bool verbose) {
    RunResult result;
    for (const std::string& name : plan.models) result.append(run_model(plan, name, verbose));
    return result;
}

}  // namespace lamina::compare
