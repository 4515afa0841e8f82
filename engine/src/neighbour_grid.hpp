#pragma once
// A uniform grid over a set of points, rebuilt every controller sample, for the two
// neighbour searches of a step: the bodies a robot's safety layer senses, and each
// chassis's nearest chassis. Building is a counting sort (O(n)); a query visits only the
// cells its radius reaches, so neither search is all pairs. Cells and the items in each
// are in a fixed order, so a query's visiting order depends only on the points.

#include <formsim/engine/formation_state.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace formsim::engine {

class NeighbourGrid {
 public:
  /// Buckets `points` (item k is points[k]; items with skip[k] are left out, when `skip`
  /// is not empty). `cellSize` (m, > 0) is the smallest cell; it grows when the points
  /// spread so far that there would be more than about `cellsPerPoint` cells per point.
  void build(const std::vector<Vec2>& points, const std::vector<char>& skip, double cellSize,
             double cellsPerPoint = 4.0);

  /// Calls f(item) for every item within `radius` of `p` (distance <= radius), and maybe
  /// a few more from the same cells: the caller measures the true distance.
  template <typename F>
  void forEachNear(const Vec2& p, double radius, F&& f) const {
    if (items_.empty()) return;
    const int x0 = cellX(p.x() - radius), x1 = cellX(p.x() + radius);
    const int y0 = cellY(p.y() - radius), y1 = cellY(p.y() + radius);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) visitCell(x, y, f);
  }

  /// Visits rings of cells around `p` outwards: ring k holds the cells k steps away (in
  /// the larger of the two axes). f(item) is called for each item of a ring; after each
  /// ring, stop(bound) is asked, with `bound` (m) a distance that every item not yet
  /// visited is at least as far from `p` as. Ends when stop says so or the grid is done.
  template <typename F, typename Stop>
  void forEachOutwards(const Vec2& p, F&& f, Stop&& stop) const {
    if (items_.empty()) return;
    const int cx = std::clamp(cellX(p.x()), 0, columns_ - 1), cy = std::clamp(cellY(p.y()), 0, rows_ - 1);
    // Distance from p to the edges of its own cell, so that the bound holds for a point
    // outside the grid too (it was clamped into the nearest cell).
    const double inX = std::min(p.x() - (origin_.x() + cx * cell_), origin_.x() + (cx + 1) * cell_ - p.x());
    const double inY = std::min(p.y() - (origin_.y() + cy * cell_), origin_.y() + (cy + 1) * cell_ - p.y());
    const double slack = std::max(0.0, std::min(inX, inY));
    const int rings = std::max({cx, columns_ - 1 - cx, cy, rows_ - 1 - cy});
    for (int k = 0; k <= rings; ++k) {
      for (int y = cy - k; y <= cy + k; ++y) {
        if (y < 0 || y >= rows_) continue;
        const bool edgeRow = y == cy - k || y == cy + k;
        for (int x = cx - k; x <= cx + k; x += edgeRow ? 1 : 2 * k) {
          visitCell(x, y, f);
          if (k == 0) break;
        }
      }
      if (stop(slack + k * cell_)) return;
    }
  }

  double cellSize() const { return cell_; }
  std::size_t size() const { return items_.size(); }

 private:
  // Clamped in double first: a query far outside the grid must not overflow an int.
  static int cellIndex(double offset, double cell, int count) {
    return static_cast<int>(std::clamp(std::floor(offset / cell), 0.0, static_cast<double>(count - 1)));
  }
  int cellX(double x) const { return cellIndex(x - origin_.x(), cell_, columns_); }
  int cellY(double y) const { return cellIndex(y - origin_.y(), cell_, rows_); }
  template <typename F>
  void visitCell(int x, int y, F& f) const {
    if (x < 0 || x >= columns_) return;
    const std::size_t c = static_cast<std::size_t>(y) * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(x);
    for (int k = cellStart_[c]; k < cellStart_[c + 1]; ++k) f(items_[static_cast<std::size_t>(k)]);
  }

  Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<int> cellStart_;  // items of cell c are items_[cellStart_[c] .. cellStart_[c + 1])
  std::vector<int> items_;
  std::vector<int> cellOf_;     // scratch: each point's cell, or -1
  std::vector<int> fill_;       // scratch: each cell's next free slot while sorting
};

}  // namespace formsim::engine
