#pragma once
// The static world the robots drive in: floor, bounding walls, walls and obstacles.

#include <formsim/engine/formation_state.hpp>

#include <vector>

namespace formsim::engine {

enum class ObstacleShape { kBox, kCircle };

struct ObstacleDef {
  ObstacleShape shape = ObstacleShape::kBox;
  Vec2 centre{0.0, 0.0};  ///< m
  Vec2 size{0.5, 0.5};    ///< m, full extent (box)
  double angle = 0.0;     ///< rad (box)
  double radius = 0.25;   ///< m (circle)
};

/// A straight wall between two points.
struct WallDef {
  Vec2 from{0.0, 0.0};     ///< m
  Vec2 to{1.0, 0.0};       ///< m
  double thickness = 0.05; ///< m
};

struct WorldDef {
  Vec2 boundsMin{-5.0, -5.0};  ///< m, lower-left corner of the arena
  Vec2 boundsMax{5.0, 5.0};    ///< m, upper-right corner
  bool enclosed = false;       ///< put walls along the bounds
  double floorFriction = 0.8;  ///< tyre-floor friction coefficient mu
  double gravity = 9.81;       ///< m/s^2, sets the tyres' normal load
  std::vector<WallDef> walls;
  std::vector<ObstacleDef> obstacles;
};

}  // namespace formsim::engine
