// The layer's sparse grid of τ × τ cells (ALGORITHM.md step 5): only cells
// that hold a sample (or that a later step names) are stored — never a
// dense bed-sized array. Each cell records which of its two voxels (τ below
// / τ above the plane) hold samples, its named state, the sample nearest
// the plane and whether an exact crossing lies in it. Cells live in a vector
// in insertion order, so every pass costs the number of stored cells.
// They are found through blocks of 8 × 8 cells: a hash table keyed by the
// block gives the block's 64 cell indices side by side, so
// the samples of one patch, which fall in few neighbouring cells, look up
// the table about once per block instead of once per cell (a table keyed
// by the cell scattered neighbouring cells over memory: each lookup missed
// the cache). Reused between layers.
#pragma once

#include <cstddef>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/slice/cell_state.hpp"

namespace lamina {

// floor(q) as an int, for q within the range of int: the cell index of a
// coordinate divided by the cell size (cheaper than std::floor on baseline
// x86-64, which has no SSE4.1 rounding instruction).
inline int floor_index(double q) {
    const int truncated = static_cast<int>(q);
    return q < truncated ? truncated - 1 : truncated;
}

// The index of the cell holding `offset` (a coordinate less the grid's
// origin) when cells are 1 / inverse_cell_size wide: what CellGrid::ix_of
// and iy_of give, for code that names a cell before the grid holds it, from
// the grid's origin and inverse_cell_size kept in locals (the sampler's
// inner loop, where the grid's members would be read again after every
// store). A multiplication, not a division: a division's latency stalled
// that loop.
inline int cell_index(double offset, double inverse_cell_size) {
    return floor_index(offset * inverse_cell_size);
}

struct Cell {
    int ix = 0, iy = 0;
    // The sides of the plane its samples lie on: side_below, side_on,
    // side_above (add_sample sets them without a branch on the height).
    static constexpr std::uint8_t side_below = 1, side_on = 2, side_above = 4;
    std::uint8_t sides = 0;
    bool in_plane = false;   // holds a sample of a patch lying in the plane
    bool crossing = false;   // holds an exact crossing of a real contour
    bool gap_filled = false; // became strong by gap filling
    CellState state = CellState::empty;
    int best_sample = -1;    // the sample with the smallest |height|
    int component = -1;      // set by separation
    double best_height = 0;

    bool below() const { return (sides & (side_below | side_on)) != 0; }  // lower voxel holds a sample
    bool above() const { return (sides & (side_on | side_above)) != 0; }  // upper voxel holds a sample
    bool off_above() const { return (sides & side_above) != 0; }  // a sample strictly above the plane
    bool off_below() const { return (sides & side_below) != 0; }  // a sample strictly below the plane
};

class CellGrid {
public:
    void reset(double cell_size, Vec2 origin = {});
    double cell_size() const { return cell_size_; }
    double inverse_cell_size() const { return inverse_cell_size_; }
    Vec2 origin() const { return origin_; }

    int ix_of(double x) const { return cell_index(x - origin_.x, inverse_cell_size_); }
    int iy_of(double y) const { return cell_index(y - origin_.y, inverse_cell_size_); }
    Vec2 centre(const Cell& cell) const;

    // The cell at (ix, iy), created EMPTY if absent.
    Cell& at(int ix, int iy);
    // The cell at (ix, iy) or nullptr. The non-const form remembers the
    // block, as at() does: a walk along a contour stays in one for many cells.
    Cell* find(int ix, int iy);
    const Cell* find(int ix, int iy) const;
    int index_of(int ix, int iy) const;  // −1 if absent (inline below)

    // Records a sample at p with signed height (z − z_plane); marks voxels.
    // Returns whether it became the cell's best sample (the first one nearest
    // the plane), the only sample a later step reads: one that did not
    // become it need not be kept.
    bool add_sample(Vec2 p, double height, double tolerance, int sample_index, bool in_plane);
    // The side bit (Cell::sides) of a height.
    static std::uint8_t side_of(double height) {
        return static_cast<std::uint8_t>(
            1u << (static_cast<unsigned>(height >= 0) + static_cast<unsigned>(height > 0)));
    }
    // Records samples of cell (ix, iy), within τ of the plane, folded: the
    // union of their sides and the first of them nearest the plane (height).
    // The same as add_sample of each in turn; returns whether the nearest
    // became the cell's best sample, numbered sample_index.
    bool add_samples(int ix, int iy, std::uint8_t sides, double height, int sample_index);

    std::vector<Cell>& cells() { return cells_; }
    const std::vector<Cell>& cells() const { return cells_; }
    std::size_t size() const { return cells_.size(); }

    // Voxel states: weak_below / weak_above / strong / empty from the voxel flags.
    void classify_voxels();

private:
    // A block holds cells [8 bx, 8 bx + 8) × [8 by, 8 by + 8) (8 × 8 measured
    // 1.5% faster a torus layer than 4 × 4, 16 × 16 no faster again).
    static constexpr int block_bits = 3;
    static constexpr int block_cells = 1 << (2 * block_bits);
    static std::uint64_t block_key(int ix, int iy) {
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix >> block_bits)) << 32) |
               static_cast<std::uint32_t>(iy >> block_bits);
    }
    // The cell's place among its block's block_cells.
    static int within_block(int ix, int iy) {
        constexpr int mask = (1 << block_bits) - 1;
        return (ix & mask) | ((iy & mask) << block_bits);
    }
    // Fibonacci hashing: the key times 2⁶⁴/φ, its top bits.
    std::size_t first_slot(std::uint64_t k) const {
        return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ULL) >> shift_);
    }
    // The slot holding block key k, or the empty slot where it would go.
    std::size_t probe(std::uint64_t k) const;
    // The block's index into blocks_, or −1 if the grid has no such block.
    int find_block(std::uint64_t k) const { return slots_[probe(k)].block; }
    int make_block(std::uint64_t k);  // find_block, creating the block if absent
    void grow();

    double cell_size_ = 1;
    double inverse_cell_size_ = 1;
    Vec2 origin_;
    std::vector<Cell> cells_;
    // Per block, its cells' indices into cells_ (−1: absent), cache-line aligned.
    struct alignas(64) Block {
        int cell[block_cells];
    };
    std::vector<Block> blocks_;
    // The table: a slot holds a block's key and its index into blocks_ (−1: empty).
    struct Slot {
        std::uint64_t key = 0;
        int block = -1;
    };
    std::vector<Slot> slots_;
    int shift_ = 0;  // 64 − log2(slots): the hash's top bits pick the slot
    std::size_t mask_ = 0;
    // The block at() looked up last (most lookups stay in it).
    std::uint64_t last_key_ = 0;
    int last_block_ = -1;
};

inline std::size_t CellGrid::probe(std::uint64_t k) const {
    std::size_t slot = first_slot(k);
    while (slots_[slot].block >= 0 && slots_[slot].key != k) slot = (slot + 1) & mask_;
    return slot;
}

inline int CellGrid::index_of(int ix, int iy) const {
    const std::uint64_t k = block_key(ix, iy);
    const int block = k == last_key_ && last_block_ >= 0 ? last_block_ : find_block(k);
    return block < 0 ? -1 : blocks_[static_cast<std::size_t>(block)].cell[within_block(ix, iy)];
}

inline Cell* CellGrid::find(int ix, int iy) {
    const std::uint64_t k = block_key(ix, iy);
    if (k != last_key_ || last_block_ < 0) {
        const int block = find_block(k);
        if (block < 0) return nullptr;
        last_block_ = block;
        last_key_ = k;
    }
    const int index = blocks_[static_cast<std::size_t>(last_block_)].cell[within_block(ix, iy)];
    return index < 0 ? nullptr : &cells_[static_cast<std::size_t>(index)];
}

inline Cell& CellGrid::at(int ix, int iy) {
    const std::uint64_t k = block_key(ix, iy);
    if (k != last_key_ || last_block_ < 0) {
        last_block_ = make_block(k);
        last_key_ = k;
    }
    int& index = blocks_[static_cast<std::size_t>(last_block_)].cell[within_block(ix, iy)];
    if (index >= 0) return cells_[static_cast<std::size_t>(index)];
    index = static_cast<int>(cells_.size());
    Cell& cell = cells_.emplace_back();
    cell.ix = ix;
    cell.iy = iy;
    return cell;
}

inline bool CellGrid::add_samples(int ix, int iy, std::uint8_t sides, double height, int sample_index) {
    Cell& cell = at(ix, iy);
    cell.sides = static_cast<std::uint8_t>(cell.sides | sides);
    if (cell.best_sample >= 0 && std::abs(height) >= std::abs(cell.best_height)) return false;
    cell.best_sample = sample_index;
    cell.best_height = height;
    return true;
}

inline bool CellGrid::add_sample(Vec2 p, double height, double tolerance, int sample_index,
                                 bool in_plane) {
    if (std::abs(height) > tolerance) return false;
    const int ix = ix_of(p.x), iy = iy_of(p.y);
    if (in_plane) at(ix, iy).in_plane = true;
    return add_samples(ix, iy, side_of(height), height, sample_index);
}

}  // namespace lamina
