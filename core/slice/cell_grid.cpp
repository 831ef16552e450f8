// Sparse cell grid: blocks of 8 × 8 cells found by open addressing with
// linear probing over block indices (Fibonacci hashing of the packed index).
#include "core/slice/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace lamina {
namespace {

constexpr std::size_t initial_slots = 1024;

int log2_of(std::size_t power_of_two) {
    int bits = 0;
    while ((std::size_t{1} << bits) < power_of_two) ++bits;
    return bits;
}

}  // namespace

void CellGrid::reset(double cell_size, Vec2 origin) {
    cell_size_ = cell_size;
    inverse_cell_size_ = 1.0 / cell_size;
    origin_ = origin;
    cells_.clear();
    blocks_.clear();
    last_block_ = -1;
    if (slots_.empty()) slots_.assign(initial_slots, Slot{});
    else std::fill(slots_.begin(), slots_.end(), Slot{});
    mask_ = slots_.size() - 1;
    shift_ = 64 - log2_of(slots_.size());
}

Vec2 CellGrid::centre(const Cell& cell) const {
    return {origin_.x + (cell.ix + 0.5) * cell_size_, origin_.y + (cell.iy + 0.5) * cell_size_};
}

const Cell* CellGrid::find(int ix, int iy) const {
    int index = index_of(ix, iy);
    return index < 0 ? nullptr : &cells_[static_cast<std::size_t>(index)];
}

void CellGrid::grow() {
    const std::vector<Slot> old = std::move(slots_);
    slots_.assign(old.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    shift_ = 64 - log2_of(slots_.size());
    for (const Slot& entry : old)
        if (entry.block >= 0) slots_[probe(entry.key)] = entry;
}

int CellGrid::make_block(std::uint64_t k) {
    const std::size_t slot = probe(k);
    if (slots_[slot].block >= 0) return slots_[slot].block;
    if ((blocks_.size() + 1) * 2 > slots_.size()) {
        grow();
        return make_block(k);
    }
    slots_[slot] = {k, static_cast<int>(blocks_.size())};
    Block& block = blocks_.emplace_back();
    std::fill(std::begin(block.cell), std::end(block.cell), -1);
    return static_cast<int>(blocks_.size()) - 1;
}

void CellGrid::classify_voxels() {
    for (Cell& cell : cells_) {
        if (cell.below() && cell.above()) cell.state = CellState::strong;
        else if (cell.below()) cell.state = CellState::weak_below;
        else if (cell.above()) cell.state = CellState::weak_above;
        else cell.state = CellState::empty;
    }
}

}  // namespace lamina
