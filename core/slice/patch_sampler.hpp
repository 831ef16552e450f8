// Sampling of one tiny patch for one slicing plane (ALGORITHM.md step 4).
// The patch is split (de Casteljau) and pieces whose control net stays more
// than τ from the plane are dropped, so only the part near the plane is
// sampled — adaptive for patches nearly parallel to it. Each remaining piece
// is evaluated on a grid fine enough that neighbouring samples are closer
// than τ/2; samples within ±τ of the plane are kept, with outward normals.
// Where the grid's heights change sign along an edge, the crossing is root-
// found on the patch (the exact intersection, beyond the seed), and crossings
// of one grid cell are linked (marching squares, saddles by the centre); in a
// piece whose height is strictly monotone along its lines, only every 4th
// line's crossing is found, and neighbouring ones are linked directly where
// that provably gives the same chains (coarse_crossings).
// Pieces lying in the plane give their outline instead (of a face lying
// wholly in the plane, only samples along the face's edge: its outline is
// traced whole, planar_outline.hpp). Pieces wholly on one
// side of the plane hold no crossing and are sampled at their corners and
// edge midpoints only (their samples only name WEAK cells; a face nearly
// parallel to the plane would otherwise cost its whole area / τ²).
// Each sample goes straight into its body's cell grid for the layer
// (cell_grid.hpp); one no nearer the plane than its cell's sample has only
// its side recorded there, and is not stored. One sampler per thread;
// scratch buffers are reused.
#pragma once

#include <vector>

#include "core/model/model.hpp"
#include "core/nurbs/bezier_patch.hpp"
#include "core/slice/cell_grid.hpp"
#include "core/slice/layer_samples.hpp"
#include "core/slice/patch_grid.hpp"
#include "core/slice/patch_index.hpp"

namespace lamina {

class PatchSampler {
public:
    // Appends the samples, crossings, links and footprints of `tiny` (of `face`)
    // for the plane z = z_plane at tolerance τ to `out`, and records each
    // sample in `cells`: the grid of the samples of tiny.body in `out` for
    // this plane, reset whenever `out` is cleared.
    void sample(const TinyPatch& tiny, const Face& face, double z_plane, double tolerance,
                LayerSamples& out, CellGrid& cells);

private:
    void sample_piece(const BezierPatch& piece, int ns, int nt, LayerSamples& out);
    void sample_border(const BezierPatch& piece, LayerSamples& out);
    void add_footprint(const BezierPatch& piece, LayerSamples& out);
    // face_lies_in_plane(*face_, z_), remembered for the last face asked.
    bool face_in_plane();
    void add_sample(const BezierPatch& piece, double s, double t, Vec3 position, double height,
                    bool in_plane, LayerSamples& out);
    // (s, t) on `piece` → local parameters on the tiny patch it was split from.
    void to_tiny(const BezierPatch& piece, double s, double t, double& ts, double& tt) const;
    // The exact crossing on the grid edge from (i, j) along t or s (heights
    // h0, h1 at its ends), or −2 if it lies outside the face's trim.
    int add_crossing(const BezierPatch& piece, int i, int j, bool along_t, double h0, double h1,
                     LayerSamples& out);
    bool kept(const BezierPatch& piece, double s, double t) const;
    // Whether the face's trim keeps all of the piece's domain (no trim edge
    // meets it); such a piece is sampled as if its face were untrimmed.
    bool wholly_kept(const BezierPatch& piece) const;
    // A crossing where the contour through grid cell (i, j) leaves the face's
    // trim, between the crossing on its edge `kept_edge` (inside) and the one
    // on `dropped_edge` (outside); see trim_exit.
    int add_trim_end(const BezierPatch& piece, int i, int j, int kept_edge, int dropped_edge,
                     LayerSamples& out);
    Vec2 cell_edge_crossing(int i, int j, int edge);
    // Marching squares over the grid cells [i_first, i_last] × [j_first,
    // j_last], linking the crossings already found on their edges.
    void march_cells(const BezierPatch& piece, int i_first, int i_last, int j_first, int j_last,
                     LayerSamples& out);
    // The crossings and links of an untrimmed piece whose height is strictly
    // monotone along s (lines_are_columns) or t, from every few lines (.cpp).
    // [i0, i1] × [j0, j1]: the grid cells that may hold crossings.
    void coarse_crossings(const BezierPatch& piece, bool lines_are_columns, int i0, int i1, int j0,
                          int j1, LayerSamples& out);
    CellGrid* cells_ = nullptr;  // the grid of the body being sampled
    const Face* face_ = nullptr;
    const Face* in_plane_face_ = nullptr;  // face_in_plane's memory
    double in_plane_z_ = 0;
    bool face_in_plane_ = false;
    bool piece_wholly_kept_ = false;  // the piece being sampled lies inside the trim
    const TinyPatch* tiny_ = nullptr;
    double z_ = 0;
    double tau_ = 0;
    PatchGrid grid_;
    std::vector<double> tiny_s_, tiny_t_;  // the grid lines' parameters on the tiny patch
    std::vector<int> near_;           // grid points within τ of the plane
    std::vector<Vec2> touch_points_;  // tangent points of the piece
    std::vector<int> edge_s_, edge_t_;
    std::vector<int> line_crossing_;  // coarse_crossings: per line, its crossing
    std::vector<BezierPatch> pool_;  // the pending pieces' reused buffers
    std::vector<int> depth_;         // their split depths
    BezierPatch piece_;              // the piece being looked at
};

// The outward unit normal at a sample (never NaN; degenerate points take the
// normal of a nearby regular point).
Vec3 sample_normal(const Sample& sample);
Vec3 crossing_normal(const Crossing& crossing);

// Grid points needed along s and t so that neighbouring grid points are at
// most `spacing` apart (a bound from the control net's differences and
// weights; the proof is in the .cpp).
void grid_resolution(const BezierPatch& patch, double spacing, int& ns, int& nt);

// The sampler's grid spacing as a fraction of τ: below the τ/2 between
// neighbouring samples that the spec asks for.
constexpr double sample_spacing_factor = 0.48;

}  // namespace lamina
