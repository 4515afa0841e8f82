#include "neighbour_grid.hpp"

#include <cassert>
#include <limits>

namespace formsim::engine {

void NeighbourGrid::build(const std::vector<Vec2>& points, const std::vector<char>& skip, double cellSize,
                         double cellsPerPoint) {
  assert(cellSize > 0.0);
  assert(skip.empty() || skip.size() == points.size());
  items_.clear();
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  std::size_t count = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!skip.empty() && skip[k]) continue;
    lo = lo.cwiseMin(points[k]);
    hi = hi.cwiseMax(points[k]);
    ++count;
  }
  columns_ = rows_ = 1;
  cellStart_.assign(2, 0);
  if (count == 0) return;
  // At most about cellsPerPoint cells per point (and at least one): a team spread over
  // kilometres gets bigger cells, not a grid that costs more than its points.
  const Vec2 extent = hi - lo;
  const double maxCells = cellsPerPoint * static_cast<double>(count) + 16.0;
  cell_ = cellSize;
  const double areaCells = (extent.x() / cell_ + 1.0) * (extent.y() / cell_ + 1.0);
  if (areaCells > maxCells) cell_ *= std::sqrt(areaCells / maxCells);
  origin_ = lo;
  columns_ = static_cast<int>(extent.x() / cell_) + 1;
  rows_ = static_cast<int>(extent.y() / cell_) + 1;
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cellStart_.assign(cells + 1, 0);
  cellOf_.assign(points.size(), -1);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!skip.empty() && skip[k]) continue;
    const int c = cellY(points[k].y()) * columns_ + cellX(points[k].x());
    cellOf_[k] = c;
    ++cellStart_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
  items_.resize(count);
  fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (cellOf_[k] < 0) continue;
    items_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(cellOf_[k])]++)] = static_cast<int>(k);
  }
}

}  // namespace formsim::engine
