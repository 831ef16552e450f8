// Sparse cell grid: open addressing with linear probing over cell indices
// (Fibonacci hashing of the packed index).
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
    last_cell_ = -1;
    if (slots_.empty()) slots_.assign(initial_slots, Slot{});
    else std::fill(slots_.begin(), slots_.end(), Slot{});
    mask_ = slots_.size() - 1;
    shift_ = 64 - log2_of(slots_.size());
}

Vec2 CellGrid::centre(const Cell& cell) const {
    return {origin_.x + (cell.ix + 0.5) * cell_size_, origin_.y + (cell.iy + 0.5) * cell_size_};
}

Cell* CellGrid::find(int ix, int iy) {
    int index = index_of(ix, iy);
    return index < 0 ? nullptr : &cells_[static_cast<std::size_t>(index)];
}
const Cell* CellGrid::find(int ix, int iy) const {
    int index = index_of(ix, iy);
    return index < 0 ? nullptr : &cells_[static_cast<std::size_t>(index)];
}

void CellGrid::grow() {
    slots_.assign(slots_.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    shift_ = 64 - log2_of(slots_.size());
    for (std::size_t i = 0; i < cells_.size(); ++i) {
        const std::uint64_t k = key(cells_[i].ix, cells_[i].iy);
        std::size_t slot = first_slot(k);
        while (slots_[slot].index >= 0) slot = (slot + 1) & mask_;
        slots_[slot] = {k, static_cast<int>(i)};
    }
}

Cell& CellGrid::at(int ix, int iy) {
    const std::uint64_t k = key(ix, iy);
    std::size_t slot = first_slot(k);
    for (;; slot = (slot + 1) & mask_) {
        const Slot& entry = slots_[slot];
        if (entry.index < 0) break;
        if (entry.key == k) return cells_[static_cast<std::size_t>(entry.index)];
    }
    if ((cells_.size() + 1) * 2 > slots_.size()) {
        grow();
        return at(ix, iy);
    }
    slots_[slot] = {k, static_cast<int>(cells_.size())};
    Cell cell;
    cell.ix = ix;
    cell.iy = iy;
    cells_.push_back(cell);
    return cells_.back();
}

void CellGrid::add_sample(Vec2 p, double height, double tolerance, int sample_index,
                          bool in_plane) {
    if (std::abs(height) > tolerance) return;
    // Successive samples of a grid usually share a cell: skip the lookup then.
    int ix = ix_of(p.x), iy = iy_of(p.y);
    if (last_cell_ < 0 || cells_[static_cast<std::size_t>(last_cell_)].ix != ix ||
        cells_[static_cast<std::size_t>(last_cell_)].iy != iy) {
        last_cell_ = static_cast<int>(&at(ix, iy) - cells_.data());
    }
    Cell& cell = cells_[static_cast<std::size_t>(last_cell_)];
    if (height <= 0) cell.below = true;
    if (height >= 0) cell.above = true;
    if (height > 0) cell.off_above = true;
    if (height < 0) cell.off_below = true;
    if (in_plane) cell.in_plane = true;
    if (cell.best_sample < 0 || std::abs(height) < std::abs(cell.best_height)) {
        cell.best_sample = sample_index;
        cell.best_height = height;
    }
}

void CellGrid::classify_voxels() {
    for (Cell& cell : cells_) {
        if (cell.below && cell.above) cell.state = CellState::strong;
        else if (cell.below) cell.state = CellState::weak_below;
        else if (cell.above) cell.state = CellState::weak_above;
        else cell.state = CellState::empty;
    }
}

}  // namespace lamina
