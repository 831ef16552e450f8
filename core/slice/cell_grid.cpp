// Sparse cell grid: open addressing with linear probing over cell indices.
#include "core/slice/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace lamina {
namespace {

std::size_t hash_key(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
}

}  // namespace

void CellGrid::reset(double cell_size, Vec2 origin) {
    cell_size_ = cell_size;
    origin_ = origin;
    cells_.clear();
    last_cell_ = -1;
    if (slots_.empty()) {
        slots_.assign(1024, -1);
        keys_.assign(1024, 0);
    } else {
        std::fill(slots_.begin(), slots_.end(), -1);
    }
    mask_ = slots_.size() - 1;
}

int CellGrid::ix_of(double x) const {
    return floor_index((x - origin_.x) / cell_size_);
}
int CellGrid::iy_of(double y) const {
    return floor_index((y - origin_.y) / cell_size_);
}
Vec2 CellGrid::centre(const Cell& cell) const {
    return {origin_.x + (cell.ix + 0.5) * cell_size_, origin_.y + (cell.iy + 0.5) * cell_size_};
}

int CellGrid::index_of(int ix, int iy) const {
    std::uint64_t k = key(ix, iy);
    for (std::size_t slot = hash_key(k) & mask_;; slot = (slot + 1) & mask_) {
        int index = slots_[slot];
        if (index < 0) return -1;
        if (keys_[slot] == k) return index;
    }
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
    std::size_t capacity = slots_.size() * 2;
    slots_.assign(capacity, -1);
    keys_.assign(capacity, 0);
    mask_ = capacity - 1;
    for (std::size_t i = 0; i < cells_.size(); ++i) {
        std::uint64_t k = key(cells_[i].ix, cells_[i].iy);
        std::size_t slot = hash_key(k) & mask_;
        while (slots_[slot] >= 0) slot = (slot + 1) & mask_;
        slots_[slot] = static_cast<int>(i);
        keys_[slot] = k;
    }
}

Cell& CellGrid::at(int ix, int iy) {
    std::uint64_t k = key(ix, iy);
    std::size_t slot = hash_key(k) & mask_;
    for (;; slot = (slot + 1) & mask_) {
        int index = slots_[slot];
        if (index < 0) break;
        if (keys_[slot] == k) return cells_[static_cast<std::size_t>(index)];
    }
    if ((cells_.size() + 1) * 2 > slots_.size()) {
        grow();
        return at(ix, iy);
    }
    slots_[slot] = static_cast<int>(cells_.size());
    keys_[slot] = k;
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
