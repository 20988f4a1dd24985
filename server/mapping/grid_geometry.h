#pragma once
// The one type that owns grid geometry (docs/style.md rule 5; Cartographer's MapLimits):
// world-to-cell, cell centre, containment and flat index. A cell's coordinates are those
// of its centre (docs/algorithms.md "Map and pose").

#include <cmath>
#include <cstddef>

#include "common/vec2.h"

namespace nxtmap {

// A cell's column (x) and row (y); (0, 0) is the lower-left cell.
struct CellIndex {
  int x = 0;
  int y = 0;
  friend constexpr bool operator==(CellIndex, CellIndex) = default;
};

// The mapped area: seed 5 used 2 cm cells over a 1.6 m x 1.6 m area.
struct GridOptions {
  double resolution_m = 0.02;
  double width_m = 1.6;
  double height_m = 1.6;
};

class GridGeometry {
 public:
  // `origin` is the world position of the lower-left corner of cell (0, 0).
  GridGeometry(Vec2 origin, double resolution_m, int width_cells, int height_cells);

  // A grid of options.width_m x options.height_m (rounded up to whole cells) whose
  // centre is `centre` (the start node, seed 3.3).
  static GridGeometry Centred(Vec2 centre, const GridOptions& options);

  Vec2 origin() const { return origin_; }
  double resolution_m() const { return resolution_m_; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t CellCount() const {
    return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  }

  // The cell whose square [lower, upper) contains `p`; may lie outside the grid.
  CellIndex WorldToCell(Vec2 p) const {
    return {FloorToCell((p.x - origin_.x) / resolution_m_), FloorToCell((p.y - origin_.y) / resolution_m_)};
  }
  Vec2 CellCentre(CellIndex c) const {
    return {origin_.x + (c.x + 0.5) * resolution_m_, origin_.y + (c.y + 0.5) * resolution_m_};
  }
  bool Contains(CellIndex c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  bool Contains(Vec2 p) const { return Contains(WorldToCell(p)); }
  // Row-major index in [0, CellCount()); `c` must be contained.
  std::size_t FlatIndex(CellIndex c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }

  friend bool operator==(const GridGeometry&, const GridGeometry&) = default;

 private:
  // floor(), kept inside int range for far-away points (outside any grid anyway).
  static int FloorToCell(double cells) {
    constexpr int kLimit = 1 << 30;
    const double f = std::floor(cells);
    if (!(f >= -kLimit)) return -kLimit;  // also NaN
    if (!(f <= kLimit)) return kLimit;
    return static_cast<int>(f);
  }

  Vec2 origin_;
  double resolution_m_;
  int width_;
  int height_;
};

}  // namespace nxtmap
