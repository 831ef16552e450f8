// Running the STEP models through both methods (see cad_run.hpp).
#include "bench/compare/cad/cad_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>

#include "bench/compare/cad/occt_shape.hpp"
#include "bench/compare/lib/cpu_clock.hpp"
#include "bench/compare/lib/layer_sweep.hpp"
#include "bench/compare/lib/polygon_score.hpp"
#include "bench/compare/lib/triangle_slicer.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "daemon/cad_import/cad_import.hpp"

namespace lamina::compare {
namespace {

// The exact loops are discretised this finely (a fiftieth of the finest τ).
constexpr double kExactChord = 1e-4;
// More planar heights than this are thinned to this many, evenly spread.
constexpr std::size_t kMaxTouchHeights = 6;

std::vector<Height> heights_of(const OcctShape& shape) {
    std::vector<double> planar = shape.horizontal_face_heights();
    if (planar.size() > kMaxTouchHeights) {
        std::vector<double> kept;
        for (std::size_t k = 0; k < kMaxTouchHeights; ++k)
            kept.push_back(planar[k * (planar.size() - 1) / (kMaxTouchHeights - 1)]);
        planar = kept;
    }
    std::vector<Height> out;
    for (double s : planar) {
        out.push_back({s - 1e-3, HeightKind::below});
        out.push_back({s, HeightKind::touch});
        out.push_back({s + 1e-3, HeightKind::above});
    }
    // Ordinary heights off the grid of round numbers, as in tests/daemon/cad_import.
    const Box3 b = shape.bounds();
    for (int k : {1, 3, 6, 8}) out.push_back({b.min.z + (b.max.z - b.min.z) * (k + 0.5 + 0.0137) / 10.25, HeightKind::ordinary});
    std::sort(out.begin(), out.end(), [](const Height& a, const Height& c) { return a.z < c.z; });
    return out;
}

// The polygon section as curves made of segments, for the pictures.
testing::ExactSection as_exact_section(const PolygonSection& s) {
    auto loop_of = [](const Ring& ring) {
        testing::ExactLoop loop;
        for (std::size_t k = 0; k < ring.size(); ++k)
            loop.pieces.push_back(testing::CurvePiece::segment(ring[k], ring[(k + 1) % ring.size()]));
        return loop;
    };
    testing::ExactSection out;
    out.z = s.z;
    for (const Region& r : s.regions) {
        testing::ExactRegion region;
        region.outer = loop_of(r.outer);
        for (const Ring& h : r.holes) region.holes.push_back({loop_of(h), std::nullopt, "hole"});
        region.planar = r.planar;
        out.regions.push_back(std::move(region));
    }
    return out;
}

// OpenCASCADE's sections at the other slicers' layer planes, shared by
// every STL of the model: their planes are the same wherever the mesh's
// bottom is (a planar face, as in every shared STEP model).
class SectionCache {
public:
    explicit SectionCache(const OcctShape& shape) : shape_(shape) {}
    const PolygonSection& at(double z) {
        const long long key = std::llround(z * 1e6);
        auto it = sections_.find(key);
        if (it == sections_.end()) it = sections_.emplace(key, shape_.section(z, kExactChord)).first;
        return it->second;
    }

private:
    const OcctShape& shape_;
    std::map<long long, PolygonSection> sections_;
};

LayerScore score(const Layer& layer, const PolygonSection& exact, double tolerance) {
    return score_against_polygons(layer, exact, tolerance);
}

void run_tessellation(const Plan& plan, const std::string& name, const OcctShape& shape, double t,
                      const std::vector<Height>& heights, const std::vector<PolygonSection>& exact,
                      SectionCache& cache, RunResult& result, bool verbose) {
    const double t0 = thread_cpu_ms();
    const std::vector<Triangle> mesh = shape.mesh(t);
    const TriangleSlicer slicer(mesh, std::max(4 * t, 0.05));
    const double prepare_ms = thread_cpu_ms() - t0;
    result.preparations.push_back({name, Method::tessellation, t, slicer.triangle_count(), 0, prepare_ms});
    result.costs.push_back({name, "prepare", Method::tessellation, t, prepare_ms});
    sweep_heights({name, Method::tessellation, t, verbose}, heights, exact,
                  [&slicer](double z) { return slicer.slice(z); }, score, result);
    if (verbose) std::fprintf(stderr, "  %s BRepMesh t=%g: %zu triangles\n", name.c_str(), t, slicer.triangle_count());
    if (plan.external) {
        const LayerScorer scorer = [&cache](const Layer& layer, double tolerance) {
            return score_against_polygons(layer, cache.at(layer.z), tolerance);
        };
        const double t1 = thread_cpu_ms();
        plan.external(name, t, mesh, scorer, result);
        result.costs.push_back({name, "other slicers", Method::tessellation, t, thread_cpu_ms() - t1});
    }
}

// One import for every τ: its trim loops are discretised within a tenth of
// the finest τ, so they are within a tenth of every τ of the plan.
void run_point_based(const Plan& plan, const CadModelFile& file, const std::vector<Height>& heights,
                     const std::vector<PolygonSection>& exact, RunResult& result, bool verbose) {
    if (plan.point_tolerances.empty()) return;
    const double finest = *std::min_element(plan.point_tolerances.begin(), plan.point_tolerances.end());
    const double t0 = thread_cpu_ms();
    const CadImport imported = import_cad_file(file.path, {finest / 10});
    const double import_ms = thread_cpu_ms() - t0;
    result.costs.push_back({file.name, "import", Method::point_based, finest, import_ms});
    for (double tau : plan.point_tolerances) {
        const SliceSettings settings{tau, 0.2};
        const double t1 = thread_cpu_ms();
        const PatchIndex index = PatchIndex::build(imported.model, settings);
        const double prepare_ms = thread_cpu_ms() - t1;
        result.preparations.push_back({file.name, Method::point_based, tau, index.tiny_patch_count(),
                                       index.bezier_patch_count(), import_ms + prepare_ms});
        result.costs.push_back({file.name, "prepare", Method::point_based, tau, prepare_ms});
        LayerSlicer slicer(index, settings);
        sweep_heights({file.name, Method::point_based, tau, verbose}, heights, exact,
                      [&slicer](double z) { return slicer.slice(z); }, score, result);
        if (verbose)
            std::fprintf(stderr, "  %s point-based tau=%g: %zu tiny patches\n", file.name.c_str(), tau,
                         index.tiny_patch_count());
    }
}

}  // namespace

std::vector<CadModelFile> shared_step_models(const std::string& models_dir) {
    std::vector<CadModelFile> out;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(models_dir, ec)) {
        const std::string ext = entry.path().extension().string();
        if (ext == ".step" || ext == ".stp") out.push_back({entry.path().filename().string(), entry.path().string()});
    }
    std::sort(out.begin(), out.end(), [](const CadModelFile& a, const CadModelFile& b) { return a.name < b.name; });
    return out;
}

RunResult run_cad_model(const Plan& plan, const CadModelFile& file, bool verbose, std::vector<std::string>& failures) {
    RunResult result;
    try {
        if (verbose) std::fprintf(stderr, "%s\n", file.name.c_str());
        const OcctShape shape(file.path);
        const std::vector<Height> heights = heights_of(shape);
        const double t0 = thread_cpu_ms();
        std::vector<PolygonSection> exact;
        for (const Height& h : heights) exact.push_back(shape.section(h.z, kExactChord));
        result.costs.push_back({file.name, "exact sections", Method::tessellation, 0, thread_cpu_ms() - t0});
        SectionCache cache(shape);
        for (double t : plan.chord_tolerances)
            run_tessellation(plan, file.name, shape, t, heights, exact, cache, result, verbose);
        run_point_based(plan, file, heights, exact, result, verbose);
        for (std::size_t k = 0; k < heights.size(); ++k)
            if (heights[k].kind == HeightKind::touch) result.exact_kept.emplace_back(file.name, as_exact_section(exact[k]));
    } catch (const std::exception& e) {
        failures.push_back(file.name + ": " + e.what());
        if (verbose) std::fprintf(stderr, "  %s failed: %s\n", file.name.c_str(), e.what());
    }
    return result;
}

}  // namespace lamina::compare
