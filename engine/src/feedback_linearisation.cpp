#include "feedback_linearisation.hpp"

#include <algorithm>
#include <cmath>

namespace formsim::engine {

Vec2 handPoint(const Eigen::Vector3d& axlePose, double d) {
  return handPoint(axlePose.head<2>(), headingAxis(axlePose.z()), d);
}

Vec2 handPoint(const Vec2& axle, const Vec2& axis, double d) {
  return {axle.x() + d * axis.x(), axle.y() + d * axis.y()};
}

UnicycleCommand lineariseHandPoint(const Vec2& u, const Vec2& axis, double d) {
  const double c = axis.x(), s = axis.y();
  return {c * u.x() + s * u.y(), (-s * u.x() + c * u.y()) / d};
}

WheelSpeeds wheelSpeeds(const UnicycleCommand& command, double wheelBase, double maxSpeed) {
  WheelSpeeds w{command.v - command.omega * wheelBase / 2, command.v + command.omega * wheelBase / 2};
  const double largest = std::max(std::abs(w.left), std::abs(w.right));
  if (largest > maxSpeed) {
    const double scale = maxSpeed / largest;
    w.left *= scale;
    w.right *= scale;
  }
  return w;
}

}  // namespace formsim::engine
