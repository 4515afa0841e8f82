#pragma once
// What a click in the play window lands on, found in world coordinates from the
// snapshot that was drawn: the reference frame's origin, a robot's chassis, or a link
// (estimation links bow to the right of their direction, as the scene drawer draws them).

#include "core/live_action.hpp"

#include <formsim/engine/snapshot.hpp>

namespace formsim::play {

struct Pick {
  enum class Kind { kNone, kReference, kRobot, kLink };
  Kind kind = Kind::kNone;
  int robot = -1;  ///< robot index (kRobot)
  LinkRef link;    ///< kLink
};

struct PickOptions {
  double tolerance = 0.05;       ///< m around the point (a few pixels at the current zoom)
  double referenceRadius = 0.0;  ///< m around the reference origin; 0: the reference is not picked
  bool links = true;             ///< whether links are drawn, hence pickable
};

Pick pickAt(const engine::WorldSnapshot& snapshot, const engine::Vec2& point,
            const PickOptions& options);

/// The centre of a robot's chassis (its pose is the axle centre).
engine::Vec2 chassisCentre(const engine::SnapshotRobot& robot);

}  // namespace formsim::play
