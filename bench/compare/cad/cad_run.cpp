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

struct Height {
    double z;
    HeightKind kind;
};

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

Row scored_row(const std::string& model, Method method, double tolerance, const Height& h, const Layer& layer,
               const PolygonSection& exact, double ms) {
    const LayerScore score = score_against_polygons(layer, exact, tolerance);
    Row row;
    row.model = model;
    row.method = method;
    row.tolerance = tolerance;
    row.z = h.z;
    row.kind = h.kind;
    row.topology_errors = score.topology_errors;
    row.hausdorff = score.hausdorff;
    row.area_error = score.area_error;
    row.exact_area = score.exact_area;
    row.layer_ms = ms;
    return row;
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

void run_tessellation(const Plan& plan, const std::string& name, const OcctShape& shape, double t,
                      const std::vector<Height>& heights, const std::map<double, PolygonSection>& exact,
                      SectionCache& cache, RunResult& result, bool verbose) {
    const double t0 = thread_cpu_ms();
    const std::vector<Triangle> mesh = shape.mesh(t);
    const TriangleSlicer slicer(mesh, std::max(4 * t, 0.05));
    result.preparations.push_back({name, Method::tessellation, t, slicer.triangle_count(), 0, thread_cpu_ms() - t0});
    for (const Height& h : heights) {
        const double t1 = thread_cpu_ms();
        Layer layer = slicer.slice(h.z);
        const double ms = thread_cpu_ms() - t1;
        result.rows.push_back(scored_row(name, Method::tessellation, t, h, layer, exact.at(h.z), ms));
        if (h.kind == HeightKind::touch && t == kPictureChord)
            result.kept.push_back({name, h.z, Method::tessellation, t, std::move(layer)});
    }
    if (verbose) std::fprintf(stderr, "  %s BRepMesh t=%g: %zu triangles\n", name.c_str(), t, slicer.triangle_count());
    if (plan.external) {
        const LayerScorer score = [&cache](const Layer& layer, double tolerance) {
            return score_against_polygons(layer, cache.at(layer.z), tolerance);
        };
        plan.external(name, t, mesh, score, result);
    }
}

void run_point_based(const CadModelFile& file, double tau, const std::vector<Height>& heights,
                     const std::map<double, PolygonSection>& exact, RunResult& result, bool verbose) {
    const SliceSettings settings{tau, 0.2};
    const double t0 = thread_cpu_ms();
    const CadImport imported = import_cad_file(file.path, {tau / 10});
    const PatchIndex index = PatchIndex::build(imported.model, settings);
    result.preparations.push_back({file.name, Method::point_based, tau, index.tiny_patch_count(),
                                   index.bezier_patch_count(), thread_cpu_ms() - t0});
    LayerSlicer slicer(index, settings);
    for (const Height& h : heights) {
        const double t1 = thread_cpu_ms();
        Layer layer = slicer.slice(h.z);
        const double ms = thread_cpu_ms() - t1;
        result.rows.push_back(scored_row(file.name, Method::point_based, tau, h, layer, exact.at(h.z), ms));
        if (verbose && !result.rows.back().topology_errors.empty())
            std::fprintf(stderr, "  %s point-based tau=%g z=%g: %s\n", file.name.c_str(), tau, h.z,
                         result.rows.back().topology_errors.front().c_str());
        if (h.kind == HeightKind::touch && tau == kPicturePoint)
            result.kept.push_back({file.name, h.z, Method::point_based, tau, std::move(layer)});
    }
    if (verbose)
        std::fprintf(stderr, "  %s point-based tau=%g: %zu tiny patches\n", file.name.c_str(), tau, index.tiny_patch_count());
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
        std::map<double, PolygonSection> exact;
        for (const Height& h : heights) exact.emplace(h.z, shape.section(h.z, kExactChord));
        SectionCache cache(shape);
        for (double t : plan.chord_tolerances)
            run_tessellation(plan, file.name, shape, t, heights, exact, cache, result, verbose);
        for (double tau : plan.point_tolerances) run_point_based(file, tau, heights, exact, result, verbose);
        for (const Height& h : heights)
            if (h.kind == HeightKind::touch) result.exact_kept.emplace_back(file.name, as_exact_section(exact.at(h.z)));
    } catch (const std::exception& e) {
        failures.push_back(file.name + ": " + e.what());
        if (verbose) std::fprintf(stderr, "  %s failed: %s\n", file.name.c_str(), e.what());
    }
    return result;
}

}  // namespace lamina::compare
