// The per-layer pipeline: sweep → sampling → (per body) exact contours, named
// cells, touches → fits → non-zero union of all bodies. See layer_slicer.hpp.
#include "core/slice/layer_slicer.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/slice/boundary.hpp"
#include "core/slice/cell_grid.hpp"
#include "core/slice/contour_chains.hpp"
#include "core/slice/contour_fit.hpp"
#include "core/slice/gap_filling.hpp"
#include "core/slice/layer_fits.hpp"
#include "core/slice/layer_samples.hpp"
#include "core/slice/patch_sampler.hpp"
#include "core/slice/planar_cells.hpp"
#include "core/slice/planar_closure.hpp"
#include "core/slice/planar_outline.hpp"
#include "core/slice/region_union.hpp"
#include "core/slice/separation.hpp"
#include "core/slice/touch_builder.hpp"

namespace lamina {

struct LayerSlicer::Engine {
    const PatchIndex* index;
    SliceSettings settings;
    PatchIndex::Sweep sweep;
    PatchSampler sampler;
    LayerSamples samples;
    // Per body, the layer's cell grid, filled by the sampler as it samples
    // (grid_in_use: reset for this layer).
    std::vector<CellGrid> grids;
    std::vector<bool> grid_in_use;
    CellNeighbours neighbours;
    ContourChainer chainer;

    Engine(const PatchIndex& i, const SliceSettings& s) : index(&i), settings(s), sweep(i) {}
    Layer slice(double z, SliceDiagnostics* diagnostics);
    CellGrid& grid_of(int body);
    // The outlines of the in-plane tiny patches of faces not wholly in the
    // plane; `faces` receives each whole in-plane face's outline rings.
    std::vector<Ring> planar_outlines(const Model& model, double z, double tau,
                                      std::vector<std::vector<Ring>>& faces);
    void slice_body(int body, std::vector<Contour>& layer_contours,
                    std::vector<std::pair<int, Touch>>& touches,
                    std::vector<std::pair<int, Touch>>& speck_touches, SliceDiagnostics* diagnostics);
};

namespace {

std::string format_z(double z) {
    std::ostringstream text;
    text.precision(10);
    text << z;
    return text.str();
}

void check_same_tolerance(const PatchIndex& index, const SliceSettings& settings) {
    if (std::abs(index.settings().tolerance_mm - settings.tolerance_mm) > 1e-12)
        throw InputError("slice settings: tolerance " + format_z(settings.tolerance_mm) +
                         " mm differs from the patch index's " +
                         format_z(index.settings().tolerance_mm) + " mm; rebuild the index");
}

// A closed contour within τ/2 of its centre: the plane a hair inside an apex
// or a pole, a region or hole below the resolution. Its cells are left to say
// what it is (a touch), as a crossing they gave nothing, and the union drops
// such a loop for want of area or bridges such a hole.
bool below_resolution(const Contour& contour, double tau, Vec2& centre) {
    if (!contour.closed || contour.points.empty()) return false;
    Vec2 sum{0, 0};
    for (Vec2 p : contour.points) sum = sum + p;
    centre = sum / static_cast<double>(contour.points.size());
    return std::all_of(contour.points.begin(), contour.points.end(),
                       [&](Vec2 p) { return distance(p, centre) <= tau / 2; });
}

// Whether a contour below the resolution has its centre in a cell of the
// component: the surface crosses the plane there, but only within that speck,
// so to the printer the component is a touch even where it is STRONG with no
// WEAK cell around (1e-7 below a cone's apex, every sample within τ of the
// plane lies in the apex's four cells, on both sides of the plane); its side
// comes from the samples' normals.
bool holds_speck(const CellGrid& grid, int component, const std::vector<Vec2>& specks) {
    return std::any_of(specks.begin(), specks.end(), [&](Vec2 centre) {
        const Cell* cell = grid.find(grid.ix_of(centre.x), grid.iy_of(centre.y));
        return cell && cell->component == component;
    });
}

// Whether any ring of the regions passes within `reach` of p.
bool ring_near(const std::vector<Region>& regions, Vec2 p, double reach) {
    auto near = [&](const Ring& ring) {
        return std::any_of(ring.begin(), ring.end(), [&](Vec2 q) { return distance(p, q) <= reach; });
    };
    return std::any_of(regions.begin(), regions.end(), [&](const Region& r) {
        return near(r.outer) || std::any_of(r.holes.begin(), r.holes.end(), near);
    });
}

// Marks every existing cell of `grid` that the contour's polyline passes
// through, at steps of at most τ/2 along each segment (the sampler's contour
// points lie up to 2τ apart where its height is monotone: patch_sampler.cpp).
void mark_crossing_cells(CellGrid& grid, const Contour& contour, double tau) {
    auto mark = [&](Vec2 p) {
        if (Cell* cell = grid.find(grid.ix_of(p.x), grid.iy_of(p.y))) cell->crossing = true;
    };
    const std::vector<Vec2>& points = contour.points;
    const std::size_t n = points.size();
    const std::size_t segments = contour.closed ? n : (n > 0 ? n - 1 : 0);
    // Each segment from its start, in steps of at most τ/2 (one step, its
    // start alone, when it is shorter); an open contour's last point after.
    for (std::size_t k = 0; k < segments; ++k) {
        const Vec2 a = points[k], b = points[k + 1 < n ? k + 1 : 0];
        const double length = distance(a, b);
        const int steps = length > tau / 2 ? static_cast<int>(std::ceil(length / (tau / 2))) : 1;
        mark(a);
        for (int step = 1; step < steps; ++step) mark(a + (b - a) * (static_cast<double>(step) / steps));
    }
    if (segments < n) mark(points[n - 1]);
}

}  // namespace

void LayerSlicer::Engine::slice_body(int body, std::vector<Contour>& layer_contours,
                                     std::vector<std::pair<int, Touch>>& touches,
                                     std::vector<std::pair<int, Touch>>& speck_touches,
                                     SliceDiagnostics* diagnostics) {
    const double tau = settings.tolerance_mm;
    std::vector<Contour> contours = chainer.build(samples, body, tau);
    CellGrid& grid = grids[static_cast<std::size_t>(body)];
    std::vector<Vec2> specks;  // centres of the contours below the resolution
    for (const Contour& contour : contours) {
        Vec2 centre;
        if (below_resolution(contour, tau, centre)) {
            specks.push_back(centre);
            continue;
        }
        mark_crossing_cells(grid, contour, tau);
    }
    grid.classify_voxels();
    neighbours.build(grid);
    fill_gaps(grid, neighbours);
    // The components with a crossing only have their cells labelled: their
    // contours are the exact ones, and their cells are named only for the
    // diagnostics (mark_crossing_boundaries below).
    std::vector<CellComponent> components = separate_crossing_free_components(grid, neighbours);
    for (std::size_t id = 0; id < components.size(); ++id) {
        const CellComponent& component = components[id];
        if (component.in_plane) {
            for (int cell : component.cells)
                grid.cells()[static_cast<std::size_t>(cell)].state = CellState::boundary;
        } else if (component.kind == ContactKind::touch_above ||
                   component.kind == ContactKind::touch_below ||
                   holds_speck(grid, static_cast<int>(id), specks)) {
            if (auto touch = build_touch(grid, component, samples.samples, tau)) {
                // Where a speck's loop survives the union, it is the answer, not the touch.
                const bool speck = !touch->points.empty() &&
                                   std::any_of(specks.begin(), specks.end(), [&](Vec2 c) {
                                       return distance(c, touch->points[0]) <= tau;
                                   });
                (speck ? speck_touches : touches).emplace_back(body, std::move(*touch));
            }
        } else {
            for (int cell : component.cells)
                grid.cells()[static_cast<std::size_t>(cell)].state = CellState::repaired_exterior;
        }
    }
    for (Contour& contour : contours) layer_contours.push_back(std::move(contour));
    if (diagnostics) {
        mark_crossing_boundaries(grid);
        for (Cell& cell : grid.cells()) {
            if (cell.state == CellState::empty) cell.state = CellState::exterior;
            diagnostics->cells.push_back(CellView{cell.ix, cell.iy, cell.state});
        }
    }
}

// One outline per in-plane face where the whole face lies in the plane,
// else the outlines of its in-plane tiny patches.
std::vector<Ring> LayerSlicer::Engine::planar_outlines(const Model& model, double z, double tau,
                                                       std::vector<std::vector<Ring>>& face_outlines) {
    std::vector<Ring> planar;
    std::set<std::pair<int, int>> faces;
    for (const InPlaneFootprint& footprint : samples.footprints) faces.emplace(footprint.body, footprint.face);
    std::set<std::pair<int, int>> whole;
    for (auto [body, face] : faces) {
        auto outline = planar_face_outline(
            model.bodies[static_cast<std::size_t>(body)].faces[static_cast<std::size_t>(face)], z,
            tau);
        if (!outline) continue;
        whole.emplace(body, face);
        face_outlines.push_back(std::move(*outline));
    }
    for (const InPlaneFootprint& footprint : samples.footprints)
        if (!whole.count({footprint.body, footprint.face}) && footprint.outline.size() >= 3)
            planar.push_back(footprint.outline);
    return planar;
}

CellGrid& LayerSlicer::Engine::grid_of(int body) {
    const auto b = static_cast<std::size_t>(body);
    if (!grid_in_use[b]) {
        grids[b].reset(settings.tolerance_mm);
        grid_in_use[b] = true;
    }
    return grids[b];
}

Layer LayerSlicer::Engine::slice(double z, SliceDiagnostics* diagnostics) {
    const double tau = settings.tolerance_mm;
    Layer layer;
    layer.z = z;
    const std::vector<const TinyPatch*>& active = sweep.advance_to(z);
    samples.clear();
    std::set<int> bodies;
    const Model& model = index->model();
    grids.resize(model.bodies.size());
    grid_in_use.assign(model.bodies.size(), false);
    for (const TinyPatch* patch : active) {
        const Face& face = model.bodies[static_cast<std::size_t>(patch->body)]
                               .faces[static_cast<std::size_t>(patch->face)];
        std::size_t before = samples.samples.size() + samples.crossings.size() +
                             samples.footprints.size();
        sampler.sample(*patch, face, z, tau, samples, grid_of(patch->body));
        if (samples.samples.size() + samples.crossings.size() + samples.footprints.size() > before)
            bodies.insert(patch->body);
    }
    if (diagnostics) {
        *diagnostics = SliceDiagnostics{};
        diagnostics->cell_size = tau;
        diagnostics->origin = {};
        diagnostics->sample_count = samples.samples.size();
        diagnostics->active_patch_count = active.size();
    }
    std::vector<Contour> contours;
    std::vector<std::pair<int, Touch>> touches, speck_touches;
    for (int body : bodies) slice_body(body, contours, touches, speck_touches, diagnostics);

    std::vector<std::vector<Ring>> planar_faces;
    std::vector<Ring> planar = planar_outlines(model, z, tau, planar_faces);
    // The fits (fit_layer_contours: short spans near the other boundaries).
    std::vector<const Ring*> in_plane;
    for (const Ring& ring : planar) in_plane.push_back(&ring);
    for (const std::vector<Ring>& face : planar_faces)
        for (const Ring& ring : face) in_plane.push_back(&ring);
    std::vector<FittedContour> fits = fit_layer_contours(contours, in_plane, tau);
    std::vector<Ring> loops;
    std::vector<std::pair<int, Ring>> body_loops;
    std::vector<std::pair<int, Ring>> open_chains;
    for (std::size_t i = 0; i < contours.size(); ++i) {
        if (contours[i].closed) {
            loops.push_back(fits[i].polyline);
            body_loops.emplace_back(contours[i].body, std::move(fits[i].polyline));
        } else {
            open_chains.emplace_back(contours[i].body, std::move(fits[i].polyline));  // closed along a face in the plane, or warned
        }
        layer.curves.push_back(std::move(fits[i].curve));
    }
    std::set<int> warned;
    for (const auto& [body, chain] : open_chains) {
        if (auto closed = close_along_planar_face(chain, planar_faces, tau)) {
            loops.push_back(*closed);
            body_loops.emplace_back(body, std::move(*closed));
        } else if (warned.insert(body).second) {
            layer.warnings.push_back("body '" + model.bodies[static_cast<std::size_t>(body)].name +
                                     "' is not closed at z=" + format_z(z) + ": open contour");
        }
    }
    // Holes thinner than τ/10 are gaps between faces, bridged (issue 3).
    layer.regions = union_regions(loops, planar, planar_faces, tau / 10);
    // A speck whose loop the union dropped (or whose hole it bridged) is its touch.
    for (auto& [body, touch] : speck_touches)
        if (!ring_near(layer.regions, touch.points[0], tau)) touches.emplace_back(body, std::move(touch));
    // A touch strictly inside another body's material is inside the union: not a touch.
    for (auto& [body, touch] : touches) {
        bool inside_other = std::all_of(touch.points.begin(), touch.points.end(), [&](Vec2 p) {
            int winding = 0;
            for (const auto& [other, ring] : body_loops)
                if (other != body) winding += winding_number(ring, p);
            return winding > 0;
        });
        if (!inside_other) layer.touches.push_back(std::move(touch));
    }
    if (diagnostics) add_planar_cells(layer.regions, tau, *diagnostics);
    return layer;
}

LayerSlicer::LayerSlicer(const PatchIndex& index, const SliceSettings& settings)
    : engine_(std::make_unique<Engine>(index, settings)) {
    check_same_tolerance(index, settings);
}
LayerSlicer::~LayerSlicer() = default;
LayerSlicer::LayerSlicer(LayerSlicer&&) noexcept = default;
LayerSlicer& LayerSlicer::operator=(LayerSlicer&&) noexcept = default;

Layer LayerSlicer::slice(double z, SliceDiagnostics* diagnostics) {
    if (!std::isfinite(z)) throw InputError("slice height must be a finite number of mm");
    return engine_->slice(z, diagnostics);
}

Layer slice_layer(const PatchIndex& index, double z, const SliceSettings& settings,
                  SliceDiagnostics* diagnostics) {
    LayerSlicer slicer(index, settings);
    return slicer.slice(z, diagnostics);
}

std::vector<double> layer_heights(const Box3& model_bounds, const SliceSettings& settings) {
    if (!std::isfinite(settings.layer_height_mm) || settings.layer_height_mm <= 0)
        throw InputError("slice settings: layer height must be a positive number of mm");
    std::vector<double> heights;
    if (model_bounds.empty()) return heights;
    double h = settings.layer_height_mm;
    for (long long i = 0;; ++i) {
        double z = model_bounds.min.z + (static_cast<double>(i) + 0.5) * h;
        if (z > model_bounds.max.z) break;
        heights.push_back(z);
    }
    return heights;
}

}  // namespace lamina
