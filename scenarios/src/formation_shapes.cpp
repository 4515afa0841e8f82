#include <formsim/scenarios/formation_shapes.hpp>

#include <formsim/engine/angle.hpp>

#include <cassert>
#include <cmath>

namespace formsim::scenarios {

using engine::kPi;
using engine::Vec2;

int defaultGridColumns(int robotCount) {
  int columns = 1;
  while (columns * columns < robotCount) {
    ++columns;
  }
  return columns;
}

std::vector<Vec2> formationOffsets(FormationShape shape, int robotCount, double size, int columns) {
  assert(robotCount >= 0);
  const int n = robotCount;
  std::vector<Vec2> slots;
  slots.reserve(static_cast<std::size_t>(n));
  switch (shape) {
    case FormationShape::kBox: {
      assert(n == 4);
      for (const double angle : {3 * kPi / 4, kPi / 4, -kPi / 4, -3 * kPi / 4}) {
        slots.emplace_back(size * std::cos(angle), size * std::sin(angle));
      }
      break;
    }
    case FormationShape::kLine:
      for (int k = 0; k < n; ++k) {
        slots.emplace_back(0.0, ((n - 1) / 2.0 - k) * size);
      }
      break;
    case FormationShape::kWedge: {
      // Rank r holds robots 2r-1 (left) and 2r (right), r * size down each arm.
      const double along = size * std::cos(kPi / 4);
      Vec2 centroid = Vec2::Zero();
      for (int k = 0; k < n; ++k) {
        const int rank = (k + 1) / 2;
        const double side = k % 2 == 1 ? 1.0 : -1.0;
        slots.emplace_back(-rank * along, side * rank * along);
        centroid += slots.back();
      }
      if (n > 0) {
        centroid /= n;
      }
      for (Vec2& slot : slots) {
        slot -= centroid;
      }
      break;
    }
    case FormationShape::kCircle:
      for (int k = 0; k < n; ++k) {
        const double angle = 2 * kPi * k / n;
        slots.emplace_back(size * std::cos(angle), size * std::sin(angle));
      }
      break;
    case FormationShape::kGrid: {
      const int cols = columns > 0 ? columns : defaultGridColumns(n);
      const int rows = (n + cols - 1) / cols;
      for (int k = 0; k < n; ++k) {
        const int row = k / cols;
        const int col = k % cols;
        slots.emplace_back(((rows - 1) / 2.0 - row) * size, ((cols - 1) / 2.0 - col) * size);
      }
      break;
    }
  }
  return slots;
}

}  // namespace formsim::scenarios
