#pragma once
// From a hand-point velocity to wheel speeds (docs/spec.md, section 4): the unicycle is feedback
// linearised about a point d ahead of its axle, where rdot = u exactly.

#include <formsim/engine/formation_state.hpp>

namespace formsim::engine {

struct UnicycleCommand {
  double v = 0.0;      ///< m/s forward
  double omega = 0.0;  ///< rad/s
};

struct WheelSpeeds {
  double left = 0.0;   ///< m/s at the tyre
  double right = 0.0;  ///< m/s at the tyre
};

/// r = (x + d cos phi, y + d sin phi) for an axle pose (x, y, phi).
Vec2 handPoint(const Eigen::Vector3d& axlePose, double d);
/// The same from the axle centre and headingAxis(phi).
Vec2 handPoint(const Vec2& axle, const Vec2& axis, double d);

/// v = cos(phi) u_x + sin(phi) u_y; omega = (-sin(phi) u_x + cos(phi) u_y) / d, with
/// `axis` = headingAxis(phi) = (cos phi, sin phi).
UnicycleCommand lineariseHandPoint(const Vec2& u, const Vec2& axis, double d);

/// v -/+ omega b / 2, both scaled down together when one exceeds `maxSpeed`, so the
/// robot keeps the commanded turning radius when it saturates.
WheelSpeeds wheelSpeeds(const UnicycleCommand& command, double wheelBase, double maxSpeed);

}  // namespace formsim::engine
