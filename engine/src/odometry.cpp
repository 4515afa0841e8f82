#include <formsim/engine/angle.hpp>
#include <formsim/engine/formation_state.hpp>
#include "odometry.hpp"

#include <cmath>

namespace formsim::engine {

Odometry::Odometry(const Eigen::Vector3d& pose, double wheelRadius, double wheelBase, int ticksPerRev,
                   const std::array<double, 2>& diameterError)
    : pose_(pose), wheelBase_(wheelBase), ticksPerRadian_(ticksPerRev / (2.0 * kPi)) {
  // Without a calibration error the factor is exactly 1.0, which leaves the distance per
  // tick the same double as before the error was modelled.
  for (int w = 0; w < 2; ++w) metresPerTick_[w] = 2.0 * kPi * wheelRadius / ticksPerRev * (1.0 + diameterError[w]);
}

void Odometry::update(const std::array<double, 2>& wheelAngles) {
  // An encoder counts whole ticks; the fraction is lost, as on a real robot.
  std::array<std::int64_t, 2> ticks;
  for (int w = 0; w < 2; ++w) ticks[w] = static_cast<std::int64_t>(std::floor(wheelAngles[w] * ticksPerRadian_));
  const double left = static_cast<double>(ticks[0] - lastTicks_[0]) * metresPerTick_[0];
  const double right = static_cast<double>(ticks[1] - lastTicks_[1]) * metresPerTick_[1];
  lastTicks_ = ticks;
  const double distance = 0.5 * (left + right);
  const double turn = (right - left) / wheelBase_;
  const double midHeading = pose_.z() + 0.5 * turn;
  const Vec2 along = headingAxis(midHeading);
  pose_.x() += distance * along.x();
  pose_.y() += distance * along.y();
  pose_.z() = wrapAngle(pose_.z() + turn);
}

}  // namespace formsim::engine
