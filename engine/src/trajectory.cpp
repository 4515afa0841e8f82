#include <formsim/engine/angle.hpp>
#include <formsim/engine/trajectory.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <iterator>

namespace formsim::engine {

namespace {
constexpr double kAtRest = 1e-9;  // m/s: below this the direction of travel is undefined
}

ReferenceTrajectory::ReferenceTrajectory(const TrajectoryDef& def) : def_(def) {
  std::stable_sort(def_.holds.begin(), def_.holds.end(),
                   [](const ReferenceHold& a, const ReferenceHold& b) { return a.t < b.t; });
  if (def_.kind != TrajectoryKind::kWaypoints) return;
  knots_.push_back(def_.start);
  knots_.insert(knots_.end(), def_.waypoints.begin(), def_.waypoints.end());
  if (def_.loop) knots_.push_back(def_.start);
  knotTimes_.push_back(0.0);
  for (std::size_t i = 1; i < knots_.size(); ++i) {
    const bool timed = !def_.waypointTimes.empty() && i - 1 < def_.waypointTimes.size();
    knotTimes_.push_back(timed ? def_.waypointTimes[i - 1]
                               : knotTimes_.back() + (knots_[i] - knots_[i - 1]).norm() / def_.speed);
  }
  // Hermite tangents: central differences inside; at rest at both ends of an open path,
  // and the same tangent at the seam of a loop, so velocity is continuous everywhere.
  const std::size_t n = knots_.size();
  knotVelocity_.assign(n, Vec2::Zero());
  for (std::size_t i = 1; i + 1 < n; ++i) {
    knotVelocity_[i] = (knots_[i + 1] - knots_[i - 1]) / (knotTimes_[i + 1] - knotTimes_[i - 1]);
  }
  if (def_.loop && n >= 3) {
    const double span = (knotTimes_[1] - knotTimes_[0]) + (knotTimes_[n - 1] - knotTimes_[n - 2]);
    const Vec2 seam = (knots_[1] - knots_[n - 2]) / span;
    knotVelocity_.front() = seam;
    knotVelocity_.back() = seam;
  }
}

ReferenceTrajectory::PathSample ReferenceTrajectory::waypointPath(double t) const {
  if (knots_.size() < 2) return {def_.start, Vec2::Zero(), Vec2::Zero()};
  const double total = knotTimes_.back();
  if (def_.loop && total > 0.0) {
    t = std::fmod(t, total);
  } else if (t >= total) {
    return {knots_.back(), Vec2::Zero(), Vec2::Zero()};
  }
  const auto upper = std::upper_bound(knotTimes_.begin(), knotTimes_.end(), t);
  const std::size_t i = std::clamp<std::size_t>(upper - knotTimes_.begin(), 1, knots_.size() - 1) - 1;
  const double tau = knotTimes_[i + 1] - knotTimes_[i];
  const double s = (t - knotTimes_[i]) / tau;
  const Vec2& p0 = knots_[i];
  const Vec2& p1 = knots_[i + 1];
  const Vec2 m0 = knotVelocity_[i] * tau;
  const Vec2 m1 = knotVelocity_[i + 1] * tau;
  const double s2 = s * s;
  const double s3 = s2 * s;
  PathSample out;
  out.position = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 +
                 (s3 - s2) * m1;
  out.velocity = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * p1 +
                  (3 * s2 - 2 * s) * m1) / tau;
  out.acceleration = ((12 * s - 6) * p0 + (6 * s - 4) * m0 + (-12 * s + 6) * p1 + (6 * s - 2) * m1) /
                     (tau * tau);
  return out;
}

ReferenceTrajectory::PathSample ReferenceTrajectory::path(double t) const {
  const Vec2 along{std::cos(def_.heading), std::sin(def_.heading)};
  switch (def_.kind) {
    case TrajectoryKind::kStatic:
      return {def_.start, Vec2::Zero(), Vec2::Zero()};
    case TrajectoryKind::kLine:
      return {def_.start + def_.speed * t * along, def_.speed * along, Vec2::Zero()};
    case TrajectoryKind::kCircle: {
      // The circle passes through the start, tangent to `heading` there.
      const double sign = def_.clockwise ? -1.0 : 1.0;
      const double rate = def_.speed / def_.radius;
      const Vec2 centre = def_.start + sign * def_.radius * perpendicular(along);
      const double angle = def_.heading - sign * kPi / 2 + sign * rate * t;
      const Vec2 radial{std::cos(angle), std::sin(angle)};
      return {centre + def_.radius * radial, sign * def_.radius * rate * perpendicular(radial),
              -def_.radius * rate * rate * radial};
    }
    case TrajectoryKind::kWaypoints:
      return waypointPath(t);
    case TrajectoryKind::kFigureEight: {
      // Lemniscate of Gerono in the frame of `heading`, crossing itself at the start.
      const double w = 2.0 * kPi / def_.period;
      const double a = def_.width / 2;
      const double b = def_.height;
      const Eigen::Matrix2d r = rotation(def_.heading);
      const double s1 = std::sin(w * t), c1 = std::cos(w * t);
      const double s2 = std::sin(2 * w * t), c2 = std::cos(2 * w * t);
      return {def_.start + r * Vec2(a * s1, 0.5 * b * s2), r * Vec2(a * w * c1, b * w * c2),
              r * Vec2(-a * w * w * s1, -2 * b * w * w * s2)};
    }
  }
  return {def_.start, Vec2::Zero(), Vec2::Zero()};
}

void ReferenceTrajectory::addHold(const ReferenceHold& hold) {
  auto& holds = def_.holds;
  if (!holds.empty() && holds.back().t == hold.t) {
    holds.back() = hold;
    return;
  }
  const auto after = std::upper_bound(holds.begin(), holds.end(), hold.t,
                                      [](double t, const ReferenceHold& h) { return t < h.t; });
  holds.insert(after, hold);
}

ReferenceSample ReferenceTrajectory::at(double t) const {
  // The hold in force is the last one whose time has come.
  const auto after = std::upper_bound(def_.holds.begin(), def_.holds.end(), t + kHoldTimeTolerance,
                                      [](double now, const ReferenceHold& h) { return now < h.t; });
  if (after == def_.holds.begin() || std::prev(after)->release) return baseAt(t);
  const ReferenceHold& hold = *std::prev(after);
  ReferenceSample out;
  out.xi.head<2>() = hold.position;
  out.xi.z() = wrapAngle(hold.theta);
  return out;
}

ReferenceSample ReferenceTrajectory::baseAt(double t) const {
  const PathSample p = path(t);
  ReferenceSample out;
  out.xi.head<2>() = p.position;
  out.xidot.head<2>() = p.velocity;
  if (def_.orientation == OrientationMode::kRate) {
    out.xi.z() = wrapAngle(def_.startTheta + def_.rotationRate * t);
    out.xidot.z() = def_.rotationRate;
    return out;
  }
  const double speed2 = p.velocity.squaredNorm();
  double direction = def_.heading;
  double turnRate = 0.0;
  if (speed2 > kAtRest * kAtRest) {
    direction = std::atan2(p.velocity.y(), p.velocity.x());
    turnRate = (p.velocity.x() * p.acceleration.y() - p.velocity.y() * p.acceleration.x()) / speed2;
  } else if (def_.kind == TrajectoryKind::kWaypoints && knots_.size() >= 2) {
    // At rest at an end of the path: face along the nearest segment.
    const auto& [a, b] = t <= 0.0 ? std::pair{knots_[0], knots_[1]}
                                  : std::pair{knots_[knots_.size() - 2], knots_.back()};
    direction = std::atan2(b.y() - a.y(), b.x() - a.x());
  }
  out.xi.z() = wrapAngle(def_.startTheta + direction);
  out.xidot.z() = turnRate;
  return out;
}

}  // namespace formsim::engine
