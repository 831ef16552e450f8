// The sampler's density: neighbouring grid points of every piece the sampler
// would sample lie closer than τ/2 (the spec's guarantee), measured on the
// surface points themselves, for the sphere, torus and cone of the test
// solids and for a patch whose weights are not a product (where a bound from
// the control net's differences alone falls short). And trimmed faces: a
// piece wholly inside its trim is sampled as an untrimmed one, a piece its
// trim's edges meet point by point; a trim that keeps the whole face gives
// the exact section either way.
#include "core/slice/patch_sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/geometry/ring_area.hpp"
#include "core/nurbs/builders.hpp"
#include "core/slice/cell_grid.hpp"
#include "core/slice/layer_slicer.hpp"

#include "core/slice/patch_grid.hpp"
#include "core/slice/patch_halving.hpp"
#include "core/slice/patch_index.hpp"
#include "core/slice/slice_settings.hpp"
#include "tests/core/slice/support/test_solids.hpp"

namespace lamina {
namespace {

using testing::SolidKind;

// The sampler splits a piece until its grid has at most this many points a side.
constexpr int piece_grid_limit = 26;

// The largest distance between neighbouring points of the ns × nt grid of `patch`.
double largest_neighbour_distance(const BezierPatch& patch, int ns, int nt) {
    std::vector<Vec3> points;
    points.reserve(static_cast<std::size_t>(ns * nt));
    for (int i = 0; i < ns; ++i)
        for (int j = 0; j < nt; ++j)
            points.push_back(patch_point(patch, static_cast<double>(i) / (ns - 1),
                                         static_cast<double>(j) / (nt - 1)));
    auto at = [&](int i, int j) { return points[static_cast<std::size_t>(i * nt + j)]; };
    double largest = 0;
    for (int i = 0; i < ns; ++i)
        for (int j = 0; j < nt; ++j) {
            if (i + 1 < ns) largest = std::max(largest, distance(at(i, j), at(i + 1, j)));
            if (j + 1 < nt) largest = std::max(largest, distance(at(i, j), at(i, j + 1)));
        }
    return largest;
}

// Splits `patch` as the sampler does (the longer grid direction in halves)
// down to a piece of at most piece_grid_limit points a side, following the
// halves picked by the bits of `path`; returns the worst neighbour distance
// of every piece on the way that is small enough to sample.
double worst_piece_spacing(BezierPatch patch, double spacing, unsigned path) {
    double worst = 0;
    for (int depth = 0; depth < 48; ++depth) {
        int ns = 0, nt = 0;
        grid_resolution(patch, spacing, ns, nt);
        ns = std::max(ns, 2);
        nt = std::max(nt, 2);
        if (std::max(ns, nt) <= piece_grid_limit) {
            worst = std::max(worst, largest_neighbour_distance(patch, ns, nt));
            break;
        }
        BezierPatch first, second;
        halve_into(patch, ns >= nt, first, second);
        patch = ((path >> (depth % 32)) & 1u) != 0 ? second : first;
    }
    return worst;
}

struct DensityCase {
    SolidKind solid;
    double tolerance;
};

class SamplerDensity : public ::testing::TestWithParam<DensityCase> {};

TEST_P(SamplerDensity, NeighbouringGridPointsAreCloserThanHalfTau) {
    const DensityCase c = GetParam();
    const Model model = testing::solid_model(c.solid);
    const PatchIndex index = PatchIndex::build(model, SliceSettings{c.tolerance, 0.2});
    const std::vector<TinyPatch> patches = index.all_tiny_patches();
    ASSERT_FALSE(patches.empty());
    const double spacing = sample_spacing_factor * c.tolerance;
    // Up to 64 tiny patches spread over the model, each down four paths.
    const std::size_t step = std::max<std::size_t>(1, patches.size() / 64);
    double worst = 0;
    int pieces = 0;
    for (std::size_t k = 0; k < patches.size(); k += step)
        for (unsigned path : {0u, ~0u, 0x55555555u, 0x33333333u}) {
            worst = std::max(worst, worst_piece_spacing(patches[k].patch, spacing, path));
            ++pieces;
        }
    EXPECT_GT(pieces, 0);
    EXPECT_LE(worst, spacing * (1 + 1e-9)) << "the resolution's bound is not one";
    EXPECT_LT(worst, c.tolerance / 2);
    // The measure is a sharp one: some piece's neighbours come within 20%
    // of the bound (above 98% on these solids), so a resolution a little
    // short of the spacing fails the checks above.
    EXPECT_GT(worst, spacing / 1.25) << "worst " << worst / spacing << " of the spacing";
}

std::string density_case_name(const ::testing::TestParamInfo<DensityCase>& info) {
    const char* names[] = {"sphere", "torus", "cone"};
    const int solid = info.param.solid == SolidKind::sphere ? 0 : info.param.solid == SolidKind::torus ? 1 : 2;
    std::string name = names[solid];
    name += "_tol";
    name += std::to_string(static_cast<int>(std::lround(info.param.tolerance * 1000)));
    name += "um";
    return name;
}

INSTANTIATE_TEST_SUITE_P(
    Solids, SamplerDensity,
    ::testing::Values(DensityCase{SolidKind::sphere, 0.005}, DensityCase{SolidKind::sphere, 0.02},
                      DensityCase{SolidKind::sphere, 0.1}, DensityCase{SolidKind::torus, 0.005},
                      DensityCase{SolidKind::torus, 0.02}, DensityCase{SolidKind::torus, 0.1},
                      DensityCase{SolidKind::cone, 0.005}, DensityCase{SolidKind::cone, 0.02},
                      DensityCase{SolidKind::cone, 0.1}),
    density_case_name);

// A bilinear patch whose weights are not a product: (1, 2) on the row s = 0,
// (2, 1) on s = 1. Its iso-t lines run between points that each row's
// weights pull to opposite ends, ~33 mm apart at t = 1/2, though the control
// net's steps along s are 1 mm: a bound from those steps and the weight
// ratio alone (4 mm per unit s) would space the grid ~8 times too coarsely.
TEST(SamplerDensity, NonProductWeightsStillGiveTheSpacing) {
    BezierPatch patch;
    patch.degree_u = 1;
    patch.degree_v = 1;
    patch.control_points.resize(4);
    auto set = [&](int i, int j, Vec3 p, double w) { patch.cp(i, j) = Vec4{p.x * w, p.y * w, p.z * w, w}; };
    set(0, 0, {0, 0, 0}, 1);
    set(0, 1, {100, 0, 0}, 2);
    set(1, 0, {0, 1, 0}, 2);
    set(1, 1, {100, 1, 0}, 1);
    // The iso-t line at t = 1/2 really is long: its ends ~33 mm apart.
    EXPECT_GT(distance(patch_point(patch, 0, 0.5), patch_point(patch, 1, 0.5)), 33);
    for (double spacing : {2.0, 0.5}) {
        int ns = 0, nt = 0;
        grid_resolution(patch, spacing, ns, nt);
        EXPECT_LE(largest_neighbour_distance(patch, ns, nt), spacing) << "spacing " << spacing;
    }
}

// Every face of `body` trimmed by its own domain rectangle grown by `margin`
// (a fraction of the domain): the trim keeps the whole face. With margin 0
// the trim's edges run along the face's borders, so the pieces there are
// sampled against the trim point by point and the others as untrimmed.
Body trimmed_by_domain(Body body, double margin) {
    for (Face& face : body.faces) {
        const NurbsSurface& s = face.surface;
        const double du = (s.u_max() - s.u_min()) * margin, dv = (s.v_max() - s.v_min()) * margin;
        face.trim = {TrimLoop{{s.u_min() - du, s.v_min() - dv},
                              {s.u_max() + du, s.v_min() - dv},
                              {s.u_max() + du, s.v_max() + dv},
                              {s.u_min() - du, s.v_max() + dv}}};
    }
    return body;
}

Layer slice_one(const Body& body, double z, double tau) {
    Model model;
    model.bodies = {body};
    const SliceSettings settings{tau, 0.2};
    const PatchIndex index = PatchIndex::build(model, settings);
    return slice_layer(index, z, settings);
}

double radial_error(const Ring& ring, double radius) {
    double worst = 0;
    for (const Vec2& p : ring) worst = std::max(worst, std::abs(std::hypot(p.x, p.y) - radius));
    return worst;
}

TEST(TrimmedSampling, ATrimKeepingTheWholeFaceGivesTheExactSection) {
    for (double margin : {0.0, 0.01})
        for (double tau : {0.1, 0.02}) {
            SCOPED_TRACE("margin " + std::to_string(margin) + " tau " + std::to_string(tau));
            // Sphere r 20 about (0, 0, 20) at z = 10: one circle of radius √300.
            const Layer sphere = slice_one(trimmed_by_domain(make_sphere({0, 0, 20}, 20), margin), 10, tau);
            ASSERT_EQ(sphere.regions.size(), 1u);
            EXPECT_TRUE(sphere.regions[0].holes.empty());
            const double r = std::sqrt(300.0);
            EXPECT_LT(radial_error(sphere.regions[0].outer, r), tau);
            EXPECT_NEAR(signed_area(sphere.regions[0].outer), std::numbers::pi * r * r,
                        2 * std::numbers::pi * r * tau);
            EXPECT_TRUE(sphere.warnings.empty());
            // Torus R 20, r 5 about (0, 0, 5) at z = 5: an annulus of radii 15 and 25.
            const Layer torus = slice_one(trimmed_by_domain(make_torus({0, 0, 5}, 20, 5), margin), 5, tau);
            ASSERT_EQ(torus.regions.size(), 1u);
            ASSERT_EQ(torus.regions[0].holes.size(), 1u);
            EXPECT_LT(radial_error(torus.regions[0].outer, 25), tau);
            EXPECT_LT(radial_error(torus.regions[0].holes[0], 15), tau);
            EXPECT_TRUE(torus.warnings.empty());
        }
}

// The box's faces, each trimmed to the part u <= 0.37 (then v <= 0.37) of
// its domain, sampled at z = 10 and 6 where the plane crosses the walls: no
// sample or crossing lies outside the kept part, though the pieces are
// sampled whole where no trim edge meets them.
TEST(TrimmedSampling, NoSampleOrCrossingLiesOutsideTheTrim) {
    std::size_t crossings = 0;
    for (bool along_u : {true, false}) {
        Body box = make_box({-20, -15, 0}, {20, 15, 20});
        for (Face& face : box.faces) {
            const NurbsSurface& s = face.surface;
            // At 0.37 of the domain, not on a border the halving makes.
            const double u_mid = s.u_min() + 0.37 * (s.u_max() - s.u_min());
            const double v_mid = s.v_min() + 0.37 * (s.v_max() - s.v_min());
            const double u1 = along_u ? u_mid : s.u_max(), v1 = along_u ? s.v_max() : v_mid;
            face.trim = {TrimLoop{{s.u_min(), s.v_min()}, {u1, s.v_min()}, {u1, v1}, {s.u_min(), v1}}};
        }
        Model model;
        model.bodies = {box};
        const double tau = 0.02;
        const PatchIndex index = PatchIndex::build(model, SliceSettings{tau, 0.2});
        PatchSampler sampler;
        LayerSamples out;
        for (const TinyPatch& tiny : index.all_tiny_patches()) {
            const Face& face = model.bodies[0].faces[static_cast<std::size_t>(tiny.face)];
            out.clear();
            CellGrid cells_at_10, cells_at_6;  // each plane's samples' grid
            cells_at_10.reset(tau);
            cells_at_6.reset(tau);
            sampler.sample(tiny, face, 10, tau, out, cells_at_10);
            sampler.sample(tiny, face, 6, tau, out, cells_at_6);
            const NurbsSurface& s = face.surface;
            const double u_limit = along_u ? s.u_min() + 0.37 * (s.u_max() - s.u_min()) : s.u_max();
            const double v_limit = along_u ? s.v_max() : s.v_min() + 0.37 * (s.v_max() - s.v_min());
            const double slack_u = 1e-9 * (s.u_max() - s.u_min()), slack_v = 1e-9 * (s.v_max() - s.v_min());
            const ParamRect& r = tiny.patch.domain;
            for (const Sample& sample : out.samples) {
                EXPECT_LE(r.u_at(sample.s), u_limit + slack_u);
                EXPECT_LE(r.v_at(sample.t), v_limit + slack_v);
            }
            for (const Crossing& crossing : out.crossings) {
                EXPECT_LE(r.u_at(crossing.s), u_limit + slack_u);
                EXPECT_LE(r.v_at(crossing.t), v_limit + slack_v);
            }
            crossings += out.crossings.size();
        }
    }
    EXPECT_GT(crossings, 0u) << "the plane crosses the kept halves of the walls";
}

// The chainer merges only shareable crossings (layer_samples.hpp): every
// crossing that lies at the same point as another, on a patch's border, a
// piece's border, a grid point on the plane, must say so. Every active tiny
// patch of the sphere, torus, cone, box and two spheres, at ordinary heights,
// at a touch height and on a face in the plane.
TEST(SamplerCrossings, CrossingsAtOnePointAreAllShareable) {
    const std::vector<std::pair<SolidKind, std::vector<double>>> cases{
        {SolidKind::sphere, {20, 33.3, 40 - 1e-3}},  {SolidKind::torus, {5, 0.7, 10}},
        {SolidKind::cone, {1e-3, 7.77, 15}},           {SolidKind::box, {5, 20}},
        {SolidKind::two_spheres, {15, 15.01}}};
    for (const double tau : {0.005, 0.02, 0.1})
        for (const auto& [kind, heights] : cases) {
            const Model model = testing::solid_model(kind);
            const PatchIndex index = PatchIndex::build(model, SliceSettings{tau, 0.2});
            for (const double z : heights) {
                PatchIndex::Sweep sweep(index);
                PatchSampler sampler;
                LayerSamples out;
                std::vector<CellGrid> grids(model.bodies.size());  // per body
                for (CellGrid& grid : grids) grid.reset(tau);
                for (const TinyPatch* tiny : sweep.advance_to(z))
                    sampler.sample(*tiny, model.bodies[static_cast<std::size_t>(tiny->body)].faces[static_cast<std::size_t>(tiny->face)],
                                   z, tau, out, grids[static_cast<std::size_t>(tiny->body)]);
                std::vector<std::size_t> order(out.crossings.size());
                for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
                auto position = [&](std::size_t k) { return out.crossings[k].position; };
                std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
                    return position(a).x < position(b).x;
                });
                std::size_t coinciding = 0;
                for (std::size_t a = 0; a < order.size(); ++a)
                    for (std::size_t b = a + 1; b < order.size() && position(order[b]).x - position(order[a]).x <= 2e-7; ++b) {
                        const Crossing& first = out.crossings[order[a]];
                        const Crossing& second = out.crossings[order[b]];
                        if (first.body != second.body || distance(first.position, second.position) > 2e-7) continue;
                        ++coinciding;
                        EXPECT_TRUE(first.shareable && second.shareable)
                            << "tau " << tau << " z " << z << " at (" << first.position.x << ", " << first.position.y << ")";
                    }
                EXPECT_GT(out.crossings.size(), 0u) << "tau " << tau << " z " << z;
                if (z == 5 || z == 20) {
                    EXPECT_GT(coinciding, 0u) << "patch borders cross the contour";
                }
            }
        }
}

}  // namespace
}  // namespace lamina
