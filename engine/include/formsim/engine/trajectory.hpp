#pragma once
// The desired formation state xi_d(t) that leaders know, with its analytic rate
// xidot_d(t) (SPEC section 2). Position and orientation are specified separately,
// because the paper's circle turns its frame at a rate that is not the path's.

#include <formsim/engine/formation_state.hpp>

#include <vector>

namespace formsim::engine {

enum class TrajectoryKind {
  kStatic,       ///< xi_d stays at the start
  kLine,         ///< constant speed along `heading`
  kCircle,       ///< constant speed on a circle through the start, tangent to `heading`
  kWaypoints,    ///< a smooth (C1 cubic Hermite) path through waypoints
  kFigureEight,  ///< a lemniscate of Gerono through the start
};

enum class OrientationMode {
  kRate,     ///< theta_d = start_theta + rotation_rate * t
  kTangent,  ///< theta_d follows the direction of travel (plus start_theta)
};

struct TrajectoryDef {
  TrajectoryKind kind = TrajectoryKind::kStatic;
  Vec2 start{0.0, 0.0};          ///< m, position of the virtual centre at t = 0
  double startTheta = 0.0;       ///< rad, orientation at t = 0 (an offset in tangent mode)
  double speed = 0.05;           ///< m/s along the path (line, circle, waypoints)
  double heading = 0.0;          ///< rad, initial direction of travel (line, circle); the
                                 ///< long axis of a figure eight
  double radius = 0.9;           ///< m (circle)
  bool clockwise = false;        ///< circle direction
  double width = 2.0;            ///< m, figure-eight extent along `heading`
  double height = 1.0;           ///< m, figure-eight extent across `heading`
  double period = 60.0;          ///< s, one figure-eight lap
  std::vector<Vec2> waypoints;   ///< m, visited in order after `start` (waypoints)
  std::vector<double> waypointTimes;  ///< s, arrival time at each waypoint; empty: from `speed`
  bool loop = false;             ///< waypoints: return to the start and repeat
  OrientationMode orientation = OrientationMode::kRate;
  double rotationRate = 0.0;     ///< rad/s (rate mode)
};

struct ReferenceSample {
  FormationState xi = FormationState::Zero();     ///< xi_d(t), theta wrapped
  FormationState xidot = FormationState::Zero();  ///< xidot_d(t)
};

class ReferenceTrajectory {
 public:
  explicit ReferenceTrajectory(const TrajectoryDef& def);
  ReferenceSample at(double t) const;
  const TrajectoryDef& def() const { return def_; }

 private:
  struct PathSample {
    Vec2 position;
    Vec2 velocity;
    Vec2 acceleration;
  };
  PathSample path(double t) const;
  PathSample waypointPath(double t) const;

  TrajectoryDef def_;
  std::vector<Vec2> knots_;         // start followed by the waypoints (and start again if looping)
  std::vector<double> knotTimes_;   // s
  std::vector<Vec2> knotVelocity_;  // m/s, Hermite tangents
};

}  // namespace formsim::engine
