// Adaptive sampling of tiny patches near a plane, with exact crossings.
#include "core/slice/patch_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/nurbs/bezier_eval.hpp"
#include "core/nurbs/knot_vector.hpp"
#include "core/slice/patch_halving.hpp"
#include "core/slice/planar_outline.hpp"
#include "core/slice/projected_net.hpp"
#include "core/slice/tangent_points.hpp"
#include "core/slice/trim_region.hpp"

namespace lamina {
namespace {

// When a piece is sampled whole and when it is halved first. Each piece
// costs a fixed amount of work besides its points (its net's bounds, its grid
// resolution, the grid's row and column curves, its crossings' set-up):
// fewer, larger pieces are cheaper where the surface rises through the
// plane's band. Where it lies nearly parallel to the plane, halving pays:
// the parts wholly on one side of the plane are then sampled at their
// borders only. A piece is steep when its control net rises more than
// steep_rise_factor · τ; a steep piece is sampled whole up to
// max_steep_piece_grid points a side, but halved across its rise while its
// grid has more than max_piece_grid points along the rise (one half may then
// lie beyond the band and be dropped); any other piece is halved while its
// grid has more than max_piece_grid points a side. (Measured on the example
// models, issue 3: a steep limit of 26 instead of 96 costs the torus 13% a
// layer; a flat limit of 96 instead of 26 doubles its flattest layers.)
constexpr int max_piece_grid = 26;
constexpr int max_steep_piece_grid = 96;
constexpr double steep_rise_factor = 3;
constexpr int max_split_depth = 48;
// In a piece whose height is monotone along its lines, crossings are root-
// found on every this many-th line (coarse_crossings): 4 × 0.48 τ < 2 τ.
constexpr int coarse_line_step = 4;

double snap(double height) { return std::abs(height) <= on_plane_epsilon_mm ? 0.0 : height; }

}  // namespace

namespace {

// A patch's projected control points (projected_net.hpp) with the weights'
// and heights' ranges: what the piece's bounds and its grid resolution are
// read from.
struct PieceNet : ProjectedNet {
    int degree_u = 0, degree_v = 0;
    double w_min = 0, w_max = 0, z_min = 0, z_max = 0;
    double half_diagonal = 0;  // of the control points' box
};

void project_net(const BezierPatch& patch, PieceNet& net) {
    project_points(patch, net);
    net.degree_u = patch.degree_u;
    net.degree_v = patch.degree_v;
    net.w_min = std::numeric_limits<double>::infinity();
    net.w_max = 0;
    net.z_min = std::numeric_limits<double>::infinity();
    net.z_max = -std::numeric_limits<double>::infinity();
    double x_min = net.z_min, x_max = net.z_max, y_min = net.z_min, y_max = net.z_max;
    for (int i = 0; i < net.rows; ++i)
        for (int j = 0; j < net.cols; ++j) {
            net.w_min = std::min(net.w_min, patch.cp(i, j).w);
            net.w_max = std::max(net.w_max, patch.cp(i, j).w);
            const Vec3 p = net.at(i, j);
            net.z_min = std::min(net.z_min, p.z);
            net.z_max = std::max(net.z_max, p.z);
            x_min = std::min(x_min, p.x);
            x_max = std::max(x_max, p.x);
            y_min = std::min(y_min, p.y);
            y_max = std::max(y_max, p.y);
        }
    const double dx = x_max - x_min, dy = y_max - y_min, dz = net.z_max - net.z_min;
    net.half_diagonal = std::sqrt(dx * dx + dy * dy + dz * dz) / 2;
}

// The iso-t curve s ↦ S(s, t) is a rational Bezier curve of degree n_u
// with control points Q_a(t) = Σ_b μ_ab(t) P_ab (μ_ab = w_ab B_b(t) / W_a(t),
// W_a = Σ_b w_ab B_b(t)) and weights W_a(t), all within [w_min, w_max]. By
// Floater's bound (Derivatives of rational Bézier curves, CAGD 9, 1992),
// |S_s| <= n_u (w_max / w_min)² max_a |Q_{a+1}(t) − Q_a(t)|, and
// Q_{a+1} − Q_a = Σ_b μ'_b (P_{a+1,b} − P_ab) + Σ_b (μ'_b − μ_b)(P_ab − C)
// for any point C (both μ sum to 1; μ' the next row's). With ρ_b =
// w_{a+1,b} / w_ab and κ_a = max ρ / min ρ, μ'_b = μ_b ρ_b / Σ_c μ_c ρ_c, so
// |μ'_b − μ_b| <= (κ_a − 1) μ_b; with C the centre of the net's bounding
// box and r its half diagonal: |Q_{a+1} − Q_a| <= max_b |P_{a+1,b} − P_ab| +
// (κ_a − 1) r (κ_a = 1 for the product weights of revolved and extruded
// surfaces, up to rounding). Likewise along t. Neighbouring grid points, 1/(n − 1) apart in
// the parameter with n − 1 = ⌈bound / spacing⌉, are then at most `spacing`
// apart along the surface, hence in space.
void resolution_of(const PieceNet& net, const BezierPatch& patch, double spacing, int& ns,
                   int& nt) {
    const double ratio = (net.w_max / net.w_min) * (net.w_max / net.w_min);
    const int rows = net.rows, cols = net.cols;
    auto at = [&](int i, int j) { return net.at(i, j); };
    // (κ − 1) r for the line (row a, or column b) and its successor, with r
    // the half diagonal of the whole net's box (at least each row's own).
    auto blend_term = [&](bool along_s, int line) {
        const int count = along_s ? cols : rows;
        double rho_min = std::numeric_limits<double>::infinity(), rho_max = 0;
        for (int k = 0; k < count; ++k) {
            const int i = along_s ? line : k, j = along_s ? k : line;
            const double w0 = patch.cp(i, j).w;
            const double w1 = along_s ? patch.cp(i + 1, j).w : patch.cp(i, j + 1).w;
            rho_min = std::min(rho_min, w1 / w0);
            rho_max = std::max(rho_max, w1 / w0);
        }
        const double kappa_minus_1 = rho_max / rho_min - 1;
        return kappa_minus_1 > 0 ? kappa_minus_1 * net.half_diagonal : 0.0;
    };
    const bool uniform = net.w_max == net.w_min;  // then every κ is 1
    double speed_s = 0, speed_t = 0;  // the largest |Q_{a+1} − Q_a| bounds, then the speeds
    for (int i = 0; i + 1 < rows; ++i) {
        double step = 0;  // squared
        for (int j = 0; j < cols; ++j) {
            const Vec3 d = at(i + 1, j) - at(i, j);
            step = std::max(step, dot(d, d));
        }
        speed_s = std::max(speed_s, std::sqrt(step) + (uniform ? 0.0 : blend_term(true, i)));
    }
    for (int j = 0; j + 1 < cols; ++j) {
        double step = 0;
        for (int i = 0; i < rows; ++i) {
            const Vec3 d = at(i, j + 1) - at(i, j);
            step = std::max(step, dot(d, d));
        }
        speed_t = std::max(speed_t, std::sqrt(step) + (uniform ? 0.0 : blend_term(false, j)));
    }
    speed_s = speed_s * net.degree_u * ratio;
    speed_t = speed_t * net.degree_v * ratio;
    auto count = [&](double speed) {
        double n = std::ceil(speed / spacing);
        return static_cast<int>(std::clamp(n, 1.0, 1e6)) + 1;
    };
    ns = count(speed_s);
    nt = count(speed_t);
}

}  // namespace

void grid_resolution(const BezierPatch& patch, double spacing, int& ns, int& nt) {
    PieceNet net;
    project_net(patch, net);
    resolution_of(net, patch, spacing, ns, nt);
}

bool PatchSampler::wholly_kept(const BezierPatch& piece) const {
    // No trim edge meets the piece's closed domain rectangle, a connected
    // set: it lies on one side of every loop, so all of it is kept or none,
    // as its centre is.
    const ParamRect& r = piece.domain;
    if (trim_meets(face_->trim, r)) return false;
    return inside_trim(face_->trim, Vec2{(r.u0 + r.u1) / 2, (r.v0 + r.v1) / 2});
}

bool PatchSampler::kept(const BezierPatch& piece, double s, double t) const {
    if (face_->trim.empty() || piece_wholly_kept_) return true;
    return inside_trim(face_->trim, Vec2{piece.domain.u_at(s), piece.domain.v_at(t)});
}

void PatchSampler::sample(const TinyPatch& tiny, const Face& face, double z_plane,
                          double tolerance, LayerSamples& out, CellGrid& cells) {
    cells_ = &cells;
    face_ = &face;
    tiny_ = &tiny;
    z_ = z_plane;
    tau_ = tolerance;
    // A stack of pieces in reused patches (pool_[0 … top) are pending): halving
    // writes into kept buffers, so the subdivision allocates nothing.
    std::size_t top = 0;
    if (pool_.empty()) pool_.resize(2);
    pool_[top++] = tiny.patch;
    depth_.assign(1, 0);
    PieceNet net;  // the current piece's
    while (top > 0) {
        piece_wholly_kept_ = false;  // sample_piece decides for the pieces it samples
        std::swap(piece_, pool_[--top]);
        const BezierPatch& piece = piece_;
        int level = depth_.back();
        depth_.pop_back();
        project_net(piece, net);
        double low = net.z_min - z_, high = net.z_max - z_;
        if (low > tau_ || high < -tau_) continue;
        if (std::abs(low) <= on_plane_epsilon_mm && std::abs(high) <= on_plane_epsilon_mm) {
            add_footprint(piece, out);
            continue;
        }
        bool one_sided = low > on_plane_epsilon_mm || high < -on_plane_epsilon_mm;
        if (one_sided) {
            // No crossing can lie in it: its samples only name WEAK cells.
            sample_border(piece, out);
            continue;
        }
        int ns = 0, nt = 0;
        resolution_of(net, piece, sample_spacing_factor * tau_, ns, nt);
        // When and along which parameter to halve (max_piece_grid above).
        const bool steep = net.z_max - net.z_min > steep_rise_factor * tau_;
        const bool rises_along_s = steep && largest_rise(net, true) >= largest_rise(net, false);
        const bool across_rise = steep && (rises_along_s ? ns : nt) > max_piece_grid;
        const bool too_fine = std::max(ns, nt) > (steep ? max_steep_piece_grid : max_piece_grid);
        if ((across_rise || too_fine) && level < max_split_depth) {
            if (pool_.size() < top + 2) pool_.resize(top + 2);
            halve_into(piece, across_rise ? rises_along_s : ns >= nt, pool_[top], pool_[top + 1]);
            top += 2;
            depth_.push_back(level + 1);
            depth_.push_back(level + 1);
            continue;
        }
        sample_piece(piece, std::max(ns, 2), std::max(nt, 2), out);
    }
}

namespace {

// unit_normal decides degeneracy relative to the tangents' lengths: at a
// cone's apex Ss × St is rounding noise (~1e-13 for tangents of ~1e-15 and
// ~30), longer than any absolute threshold, and points anywhere.
Vec3 outward_normal(const TinyPatch& tiny, double s, double t, bool reversed) {
    const Vec3 normal = unit_normal(tiny.patch, s, t);
    return reversed ? -normal : normal;
}

}  // namespace

Vec3 sample_normal(const Sample& sample) {
    return outward_normal(*sample.patch, sample.s, sample.t, sample.reversed);
}

Vec3 crossing_normal(const Crossing& crossing) {
    return outward_normal(*crossing.patch, crossing.s, crossing.t, crossing.reversed);
}

inline void PatchSampler::to_tiny(const BezierPatch& piece, double s, double t, double& ts,
                           double& tt) const {
    // Through the face's (u, v).
    const ParamRect& whole = tiny_->patch.domain;
    double u = piece.domain.u_at(s), v = piece.domain.v_at(t);
    ts = std::clamp(whole.u1 > whole.u0 ? (u - whole.u0) / (whole.u1 - whole.u0) : s, 0.0, 1.0);
    tt = std::clamp(whole.v1 > whole.v0 ? (v - whole.v0) / (whole.v1 - whole.v0) : t, 0.0, 1.0);
}

inline void PatchSampler::add_sample(const BezierPatch& piece, double s, double t, Vec3 position,
                              double height, bool in_plane, LayerSamples& out) {
    // The grid keeps, per cell, which sides of the plane its samples lie on
    // and the first sample nearest the plane: a sample no nearer than its
    // cell's has its side recorded and is not stored.
    if (!cells_->add_sample(position.xy(), height, tau_, static_cast<int>(out.samples.size()), in_plane))
        return;
    double ts = 0, tt = 0;
    to_tiny(piece, s, t, ts, tt);
    out.samples.push_back(Sample{position, height, tiny_, ts, tt, tiny_->body, tiny_->face,
                                 face_->reversed, in_plane});
}

int PatchSampler::add_crossing(const BezierPatch& piece, int i, int j, bool along_t, double h0,
                               double h1, LayerSamples& out) {
    double s = 0, t = 0;
    Vec3 point;
    grid_.edge_crossing(i, j, along_t, z_, h0, h1, s, t, point);
    if (!kept(piece, s, t)) return -2;
    double ts = 0, tt = 0;
    to_tiny(piece, s, t, ts, tt);
    const bool on_vertex = h0 == 0 || h1 == 0;
    // The edge lies on the piece's border when it runs along a border line.
    const bool on_border = along_t ? (i == 0 || i == grid_.ns() - 1) : (j == 0 || j == grid_.nt() - 1);
    out.crossings.push_back(Crossing{point.xy(), tiny_, ts, tt, tiny_->body, tiny_->face,
                                     face_->reversed, on_vertex, on_vertex || on_border});
    return static_cast<int>(out.crossings.size()) - 1;
}

// Cell (i, j)'s edge 0 bottom (along s at j), 1 right (along t at i + 1),
// 2 top (along s at j + 1), 3 left (along t at i): its crossing's (s, t).
Vec2 PatchSampler::cell_edge_crossing(int i, int j, int edge) {
    const int ei = edge == 1 ? i + 1 : i, ej = edge == 2 ? j + 1 : j;
    const bool along_t = edge == 1 || edge == 3;
    const int ni = along_t ? ei : ei + 1, nj = along_t ? ej + 1 : ej;
    const double h0 = grid_.height_at(ei, ej), h1 = grid_.height_at(ni, nj);
    double s = 0, t = 0;
    Vec3 point;
    grid_.edge_crossing(ei, ej, along_t, z_, h0, h1, s, t, point);
    return {s, t};
}

int PatchSampler::add_trim_end(const BezierPatch& piece, int i, int j, int kept_edge,
                               int dropped_edge, LayerSamples& out) {
    const ParamRect& r = piece.domain;
    auto face_uv = [&](Vec2 st) { return Vec2{r.u_at(st.x), r.v_at(st.y)}; };
    const Vec2 uv = trim_exit(face_->trim, face_uv(cell_edge_crossing(i, j, kept_edge)),
                              face_uv(cell_edge_crossing(i, j, dropped_edge)));
    const double s = r.u1 > r.u0 ? (uv.x - r.u0) / (r.u1 - r.u0) : 0.0;
    const double t = r.v1 > r.v0 ? (uv.y - r.v0) / (r.v1 - r.v0) : 0.0;
    double ts = 0, tt = 0;
    to_tiny(piece, s, t, ts, tt);
    out.crossings.push_back(Crossing{patch_point(piece, s, t).xy(), tiny_, ts, tt, tiny_->body, tiny_->face,
                                     face_->reversed, false});
    return static_cast<int>(out.crossings.size()) - 1;
}

void PatchSampler::sample_piece(const BezierPatch& piece, int ns, int nt, LayerSamples& out) {
    grid_.evaluate(piece, ns, nt, z_, tau_);
    const std::vector<double>& heights = grid_.heights();
    auto h = [&](int i, int j) { return heights[static_cast<std::size_t>(i * nt + j)]; };
    // A piece wholly inside its face's trim is sampled as an untrimmed one.
    piece_wholly_kept_ = !face_->trim.empty() && wholly_kept(piece);
    const bool trimmed = !face_->trim.empty() && !piece_wholly_kept_;
    // Untrimmed and monotone: no touch (tangent_points), crossings from a
    // few lines (coarse_crossings); near_ is not needed.
    const MonotoneDirection monotone = height_monotone_direction(piece);
    const MonotoneDirection direction = trimmed ? MonotoneDirection::none : monotone;
    const bool collect_near = direction == MonotoneDirection::none;
    near_.clear();
    // The local parameters of the grid's lines on the tiny patch: affine in
    // the piece's (the piece's domain lies within the tiny patch's).
    tiny_s_.resize(static_cast<std::size_t>(ns));
    tiny_t_.resize(static_cast<std::size_t>(nt));
    for (int i = 0; i < ns; ++i) {
        double ts = 0, tt = 0;
        to_tiny(piece, static_cast<double>(i) / (ns - 1), 0, ts, tt);
        tiny_s_[static_cast<std::size_t>(i)] = ts;
    }
    for (int j = 0; j < nt; ++j) {
        double ts = 0, tt = 0;
        to_tiny(piece, 0, static_cast<double>(j) / (nt - 1), ts, tt);
        tiny_t_[static_cast<std::size_t>(j)] = tt;
    }
    const int near_first = grid_.first_col(), near_last = grid_.last_col();
    const Sample base{{}, 0, tiny_, 0, 0, tiny_->body, tiny_->face, face_->reversed, false};
    // Neighbouring points of a row mostly fall in one cell: a run of them is
    // folded (its sides, its first point nearest the plane) and recorded in
    // the grid once, as recording each in turn would.
    struct Run {
        int ix = 0, iy = 0, j = 0;  // its cell; its nearest point's column
        std::uint8_t sides = 0;     // 0: no run open
        double height = 0;
        Vec3 position;
    } run;
    auto close_run = [&](int i) {
        if (run.sides == 0) return;
        if (cells_->add_samples(run.ix, run.iy, run.sides, run.height, static_cast<int>(out.samples.size()))) {
            Sample& sample = out.samples.emplace_back(base);
            sample.position = run.position;
            sample.height = run.height;
            sample.s = tiny_s_[static_cast<std::size_t>(i)];
            sample.t = tiny_t_[static_cast<std::size_t>(run.j)];
        }
        run.sides = 0;
    };
    // The cells' placing, as the grid's ix_of / iy_of (cell_index).
    const Vec2 origin = cells_->origin();
    const double inverse_cell = cells_->inverse_cell_size();
    for (int i = grid_.first_row(); i <= grid_.last_row(); ++i) {
        if (!grid_.needed_row(i)) continue;  // wholly far from the plane: its side only
        const double* row = &heights[static_cast<std::size_t>(i * nt)];
        for (int j = near_first; j <= near_last; ++j) {
            const double height = row[j];
            if (std::abs(height) > tau_) continue;  // far columns hold ±far_mm
            if (collect_near) near_.push_back(i * nt + j);
            if (trimmed && !kept(piece, static_cast<double>(i) / (ns - 1), static_cast<double>(j) / (nt - 1)))
                continue;
            const Vec3 p = grid_.at(i, j);
            const int ix = cell_index(p.x - origin.x, inverse_cell);
            const int iy = cell_index(p.y - origin.y, inverse_cell);
            if (run.sides != 0 && (ix != run.ix || iy != run.iy)) close_run(i);
            if (run.sides == 0) {
                run.ix = ix;
                run.iy = iy;
            } else if (std::abs(height) >= std::abs(run.height)) {
                run.sides = static_cast<std::uint8_t>(run.sides | CellGrid::side_of(height));
                continue;
            }
            run.sides = static_cast<std::uint8_t>(run.sides | CellGrid::side_of(height));
            run.height = height;
            run.j = j;
            run.position = p;
        }
        close_run(i);
    }
    // Every point within τ of the plane, and its neighbours, lie in the
    // window of needed rows and columns; points outside it are far, all of
    // one side across each grid edge: no crossing, no touch.
    const int first_row = grid_.first_row(), last_row = grid_.last_row();
    const int first_col = grid_.first_col(), last_col = grid_.last_col();
    if (first_row > last_row || first_col > last_col) return;
    // Touches between grid points: samples exactly on the plane.
    touch_points_.clear();
    tangent_points(piece, z_, heights, ns, nt, tau_, near_, monotone, touch_points_);
    for (Vec2 st : touch_points_) {
        const Vec3 p = patch_point(piece, st.x, st.y);
        if (kept(piece, st.x, st.y)) add_sample(piece, st.x, st.y, p, 0.0, false, out);
    }
    // Crossings on grid edges: +1 side is height >= 0. Neighbouring grid
    // points lie at most 0.48 τ apart in space (grid_resolution's bound),
    // so their heights differ by less than that: the two ends of an edge on
    // both sides of the plane lie within τ of it, and the edge is found from
    // its first end in near_ (increasing indices: the order of a scan row by
    // row, so the crossings are numbered as by one).
    const int i0 = std::max(first_row - 1, 0), i1 = std::min(last_row, ns - 2);
    const int j0 = std::max(first_col - 1, 0), j1 = std::min(last_col, nt - 2);
    edge_s_.assign(static_cast<std::size_t>(ns * nt), -1);
    edge_t_.assign(static_cast<std::size_t>(ns * nt), -1);
    if (direction != MonotoneDirection::none) {
        coarse_crossings(piece, direction == MonotoneDirection::along_s, i0, i1, j0, j1, out);
        return;
    }
    auto es = [&](int i, int j) -> int& { return edge_s_[static_cast<std::size_t>(i * nt + j)]; };
    auto et = [&](int i, int j) -> int& { return edge_t_[static_cast<std::size_t>(i * nt + j)]; };
    for (int k : near_) {
        const int i = k / nt, j = k - i * nt;
        const bool up = h(i, j) >= 0;
        if (i + 1 < ns && (h(i + 1, j) >= 0) != up)
            es(i, j) = add_crossing(piece, i, j, false, h(i, j), h(i + 1, j), out);
        if (j + 1 < nt && (h(i, j + 1) >= 0) != up)
            et(i, j) = add_crossing(piece, i, j, true, h(i, j), h(i, j + 1), out);
    }
    // The cells holding those edges.
    march_cells(piece, i0, i1, std::max(j0 - 1, 0), j1, out);
}

void PatchSampler::march_cells(const BezierPatch& piece, int i_first, int i_last, int j_first,
                               int j_last, LayerSamples& out) {
    const int ns = grid_.ns(), nt = grid_.nt();
    auto h = [&](int i, int j) { return grid_.height_at(i, j); };
    auto s_of = [&](int i) { return static_cast<double>(i) / (ns - 1); };
    auto t_of = [&](int j) { return static_cast<double>(j) / (nt - 1); };
    auto es = [&](int i, int j) { return edge_s_[static_cast<std::size_t>(i * nt + j)]; };
    auto et = [&](int i, int j) { return edge_t_[static_cast<std::size_t>(i * nt + j)]; };
    auto link = [&](int a, int b) {
        if (a >= 0 && b >= 0) out.links.push_back(CrossingLink{a, b});
    };
    for (int i = i_first; i <= std::min(i_last, ns - 2); ++i)
        for (int j = j_first; j <= std::min(j_last, nt - 2); ++j) {
            int bottom = es(i, j), top = es(i, j + 1), left = et(i, j), right = et(i + 1, j);
            if ((bottom & top & left & right) == -1) continue;  // all −1: no crossing
            int present = (bottom != -1) + (top != -1) + (left != -1) + (right != -1);
            if (present == 2) {
                int found[2], k = 0, edge[2] = {0, 0};
                const int ids[4] = {bottom, right, top, left};
                for (int e = 0; e < 4; ++e)
                    if (ids[e] != -1) edge[k] = e, found[k++] = ids[e];
                if ((found[0] == -2) != (found[1] == -2)) {
                    // The contour leaves the trim inside this cell: end it on the trim.
                    const bool first_kept = found[0] >= 0;
                    found[first_kept ? 1 : 0] = add_trim_end(piece, i, j, edge[first_kept ? 0 : 1],
                                                             edge[first_kept ? 1 : 0], out);
                }
                link(found[0], found[1]);
            } else if (present == 4) {
                double centre = patch_z(piece, (s_of(i) + s_of(i + 1)) / 2,
                                            (t_of(j) + t_of(j + 1)) / 2) - z_;
                if ((snap(centre) >= 0) == (h(i, j) >= 0)) {
                    link(bottom, right);
                    link(left, top);
                } else {
                    link(bottom, left);
                    link(right, top);
                }
            }
        }
}

// Crossings of an untrimmed piece (or one wholly inside its face's trim:
// wholly_kept) whose height is strictly monotone along
// its lines (columns s ↦ S(s, t_j) when lines_are_columns, else rows),
// root-found on every coarse_line_step-th line only. Why that is safe:
// (1) along each line the height is strictly monotone (tangent_points.hpp's
// proof), so the grid heights along it change sign at most once: one
// crossing per line at most, and no grid cell has four crossings (that
// needs two neighbouring lines monotone the opposite ways), so no saddle.
// (2) Marching squares over the fine grid of a strip between two chosen
// lines L0 < L1 then joins the crossings of the strip into chains whose
// ends are crossings on L0, on L1 or on the strip's two rails (the border
// lines across, s = 0 and 1 for columns): each cell holds 0 or 2 crossings,
// and every crossing inside the strip's closure lies on two cells of it
// except those on its border. With no sign change on the rails' grid edges
// within the strip and one crossing on each of L0 and L1, there is exactly
// one chain, from L0's to L1's (no closed chain: a loop of the marching
// passes from one side of some line to the other and back, through two
// crossings on that line; no chain ends on a rail or inside); with
// neither, none;
// one alone cannot happen (a chain has two ends) and is left to the fine
// path, as are rail sign changes, a line with more than one sign change
// (rounding) and ends more than 2τ apart. (3) So the one link L0 → L1 gives
// the same chains, node for node at their ends, as the fine marching did,
// minus the interior crossings; the ends on the piece's border (the first
// and last lines are always chosen, the rails' crossings are the fine
// path's own) are found on the same grid edges as before, so they merge
// with the neighbouring pieces' as before. (4) Consecutive contour points
// are then at most 2τ apart (checked): the fits' short spans (at most 2τ,
// contour_fit.hpp) remain possible, and slice_body marks the cells along
// each segment, not only at its points.
void PatchSampler::coarse_crossings(const BezierPatch& piece, bool lines_are_columns, int i0,
                                    int i1, int j0, int j1, LayerSamples& out) {
    const int ns = grid_.ns(), nt = grid_.nt();
    auto h = [&](int i, int j) { return grid_.height_at(i, j); };
    auto es = [&](int i, int j) -> int& { return edge_s_[static_cast<std::size_t>(i * nt + j)]; };
    auto et = [&](int i, int j) -> int& { return edge_t_[static_cast<std::size_t>(i * nt + j)]; };
    // In line coordinates: line L, position p along it.
    const int lines = lines_are_columns ? nt : ns, positions = lines_are_columns ? ns : nt;
    const int p0 = lines_are_columns ? i0 : j0, p1 = lines_are_columns ? i1 : j1;  // edges p → p + 1
    const int l0 = lines_are_columns ? j0 : i0, l1 = lines_are_columns ? j1 : i1;  // cells L → L + 1
    auto height = [&](int line, int p) { return lines_are_columns ? h(p, line) : h(line, p); };
    // The crossing on line L between p and p + 1 (the edge along the line).
    auto line_edge = [&](int line, int p) -> int& { return lines_are_columns ? es(p, line) : et(line, p); };
    auto find_line_edge = [&](int line, int p) {
        line_edge(line, p) = lines_are_columns
                                 ? add_crossing(piece, p, line, false, h(p, line), h(p + 1, line), out)
                                 : add_crossing(piece, line, p, true, h(line, p), h(line, p + 1), out);
    };
    // The crossing at position p between lines L and L + 1 (the edge across).
    auto find_across_edge = [&](int p, int line) {
        if (lines_are_columns) et(p, line) = add_crossing(piece, p, line, true, h(p, line), h(p, line + 1), out);
        else es(line, p) = add_crossing(piece, line, p, false, h(line, p), h(line + 1, p), out);
    };
    auto changes = [&](double a, double b) { return (a >= 0) != (b >= 0); };
    // The chosen lines: every coarse_line_step-th, the first and last always.
    // The ones that can hold a crossing lie in [l0, l1 + 1].
    line_crossing_.assign(static_cast<std::size_t>(lines), -1);
    auto scan_line = [&](int line) {  // its crossing's id, −1 none, −3 several
        int found = -1;
        for (int p = p0; p <= p1; ++p)
            if (changes(height(line, p), height(line, p + 1))) {
                find_line_edge(line, p);
                found = found == -1 ? line_edge(line, p) : -3;
            }
        line_crossing_[static_cast<std::size_t>(line)] = found;
    };
    const double max_link = 2 * tau_;
    int previous = 0;
    if (previous >= l0 - 1 && previous <= l1 + 1) scan_line(previous);
    while (previous < lines - 1) {
        const int next = std::min(previous + coarse_line_step, lines - 1);
        const int strip_first = previous, strip_last = next - 1;  // its cells
        if (strip_last < l0 - 1 || strip_first > l1) {  // wholly far: nothing in it
            previous = next;
            continue;
        }
        if (next <= l1 + 1) scan_line(next);
        const int a = line_crossing_[static_cast<std::size_t>(previous)];
        const int b = line_crossing_[static_cast<std::size_t>(next)];
        bool rails_change = false;
        for (int line = strip_first; line <= strip_last && !rails_change; ++line)
            rails_change = changes(height(line, 0), height(line + 1, 0)) ||
                           changes(height(line, positions - 1), height(line + 1, positions - 1));
        const bool direct = !rails_change && a != -3 && b != -3 &&
                            ((a < 0 && b < 0) ||
                             (a >= 0 && b >= 0 &&
                              distance(out.crossings[static_cast<std::size_t>(a)].position,
                                       out.crossings[static_cast<std::size_t>(b)].position) <= max_link));
        if (direct) {
            if (a >= 0) out.links.push_back(CrossingLink{a, b});
        } else {
            // The fine path within the strip, sharing the crossings on its
            // two bounding lines.
            for (int line = strip_first + 1; line <= strip_last; ++line)
                for (int p = p0; p <= p1; ++p)
                    if (changes(height(line, p), height(line, p + 1))) find_line_edge(line, p);
            for (int p = std::max(p0, 0); p <= std::min(p1 + 1, positions - 1); ++p)
                for (int line = strip_first; line <= strip_last; ++line)
                    if (changes(height(line, p), height(line + 1, p))) find_across_edge(p, line);
            if (lines_are_columns) march_cells(piece, i0, i1, strip_first, strip_last, out);
            else march_cells(piece, strip_first, strip_last, j0, j1, out);
        }
        previous = next;
    }
}

void PatchSampler::sample_border(const BezierPatch& piece, LayerSamples& out) {
    // Corners and edge midpoints: enough to name the WEAK cells around.
    for (double s : {0.0, 0.5, 1.0})
        for (double t : {0.0, 0.5, 1.0}) {
            if (s == 0.5 && t == 0.5) continue;
            Vec3 p = patch_point(piece, s, t);
            double height = snap(p.z - z_);
            if (std::abs(height) <= tau_ && kept(piece, s, t))
                add_sample(piece, s, t, p, height, false, out);
        }
}

bool PatchSampler::face_in_plane() {
    if (in_plane_face_ != face_ || in_plane_z_ != z_) {
        in_plane_face_ = face_;
        in_plane_z_ = z_;
        face_in_plane_ = face_lies_in_plane(*face_, z_);  // as planar_face_outline decides it
    }
    return face_in_plane_;
}

void PatchSampler::add_footprint(const BezierPatch& piece, LayerSamples& out) {
    // The outline at a spacing of 2τ (chord error far below τ/4 for any
    // curvature radius above 2τ); its points also become in-plane samples.
    // A face lying wholly in the plane has its outline traced whole from its
    // edges (planar_outline.hpp): its pieces only name it, and give in-plane
    // samples where the face ends (along the face's own border and its trim),
    // where another face of the body meets it. Inside it they would name
    // cells no other face of the body can reach (a cone's base disc: half the
    // layer's cost).
    const bool whole_face = face_in_plane();
    const NurbsSurface& surface = face_->surface;
    const ParamRect& r = piece.domain;
    int ns = 0, nt = 0;
    grid_resolution(piece, 2 * tau_, ns, nt);
    ns = std::max(ns, 2);
    nt = std::max(nt, 2);
    InPlaneFootprint footprint{tiny_->body, tiny_->face, {}};
    bool have_last = false;
    Vec2 last;
    auto visit = [&](double s, double t) {
        if (!kept(piece, s, t)) return;
        Vec3 p = patch_point(piece, s, t);
        if (have_last && distance(last, p.xy()) < 1e-12) return;
        have_last = true;
        last = p.xy();
        if (!whole_face) footprint.outline.push_back(p.xy());
        add_sample(piece, s, t, p, 0.0, true, out);
    };
    // Which of the piece's sides to walk: all of them, or of a whole face
    // the ones on the face's border.
    const bool bottom = !whole_face || r.v0 == surface.v_min(), right = !whole_face || r.u1 == surface.u_max();
    const bool top = !whole_face || r.v1 == surface.v_max(), left = !whole_face || r.u0 == surface.u_min();
    if (bottom) for (int i = 0; i < ns - 1; ++i) visit(static_cast<double>(i) / (ns - 1), 0);
    if (right) for (int j = 0; j < nt - 1; ++j) visit(1, static_cast<double>(j) / (nt - 1));
    if (top) for (int i = ns - 1; i > 0; --i) visit(static_cast<double>(i) / (ns - 1), 1);
    if (left) for (int j = nt - 1; j > 0; --j) visit(0, static_cast<double>(j) / (nt - 1));
    // The face's trim boundary inside the piece: in-plane samples along the
    // face's edge, which the piece's border may miss (a disc trimmed out of
    // a square plane).
    if (!face_->trim.empty()) {
        for (Vec2 uv : trim_points_within(face_->trim, r, (r.u1 - r.u0) / (ns - 1), (r.v1 - r.v0) / (nt - 1))) {
            const double s = r.u1 > r.u0 ? (uv.x - r.u0) / (r.u1 - r.u0) : 0.0;
            const double t = r.v1 > r.v0 ? (uv.y - r.v0) / (r.v1 - r.v0) : 0.0;
            add_sample(piece, s, t, patch_point(piece, s, t), 0.0, true, out);
        }
    }
    // Kept even when the piece's border lies outside the trim: it still
    // names the face as lying in the plane, and the face's outline comes
    // from its trim loops.
    out.footprints.push_back(std::move(footprint));
}

}  // namespace lamina
