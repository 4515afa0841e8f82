#include "chassis_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace formsim::engine {

namespace {

std::array<Vec2, 4> corners(const OrientedBox& b) {
  const Vec2 u = b.axis * b.half.x(), v = perpendicular(b.axis) * b.half.y();
  return {b.centre + u + v, b.centre + u - v, b.centre - u - v, b.centre - u + v};
}

// Half the box's extent along a direction, times the direction's length.
double radiusAlong(const OrientedBox& b, const Vec2& direction) {
  return b.half.x() * std::abs(b.axis.dot(direction)) + b.half.y() * std::abs(perpendicular(b.axis).dot(direction));
}

// Squared distance from a point outside the box to it (0 for a point inside).
double squaredDistanceOutside(const Vec2& p, const OrientedBox& box) {
  const Vec2 d = p - box.centre;
  const double beyondX = std::max(std::abs(d.dot(box.axis)) - box.half.x(), 0.0);
  const double beyondY = std::max(std::abs(d.dot(perpendicular(box.axis))) - box.half.y(), 0.0);
  return beyondX * beyondX + beyondY * beyondY;
}

}  // namespace

OrientedBox chassisBox(const Vec2& axle, const Vec2& axis, double length, double width, double axleOffset) {
  return {axle - axleOffset * axis, axis, {0.5 * length, 0.5 * width}};
}

double circumradius(const OrientedBox& box) { return box.half.norm(); }

bool boxesOverlap(const OrientedBox& a, const OrientedBox& b) {
  const Vec2 gap = b.centre - a.centre;
  const std::array<Vec2, 4> axes{a.axis, perpendicular(a.axis), b.axis, perpendicular(b.axis)};
  for (const Vec2& axis : axes) {
    if (std::abs(gap.dot(axis)) > radiusAlong(a, axis) + radiusAlong(b, axis)) return false;
  }
  return true;
}

double boxDistance(const OrientedBox& a, const OrientedBox& b) {
  if (boxesOverlap(a, b)) return 0.0;
  // Two convex polygons that do not overlap are closest at a vertex of one of them, and
  // no vertex lies inside the other box; squared distances, one root at the end (the
  // root is monotonic and correctly rounded, so this is the least of the eight roots).
  double best2 = std::numeric_limits<double>::infinity();
  for (const Vec2& p : corners(a)) best2 = std::min(best2, squaredDistanceOutside(p, b));
  for (const Vec2& p : corners(b)) best2 = std::min(best2, squaredDistanceOutside(p, a));
  return std::sqrt(best2);
}

double separationAlongCentres(const OrientedBox& a, const OrientedBox& b) {
  const Vec2 gap = b.centre - a.centre;
  const double distance = gap.norm();
  if (distance == 0.0) return -std::numeric_limits<double>::infinity();
  // A box's extent along a direction is linear in it: measured along the gap itself and
  // divided once by its length (a bound, so a rounding either way is of no account).
  return distance - (radiusAlong(a, gap) + radiusAlong(b, gap)) / distance;
}

SignedDistance signedDistance(const Vec2& p, const OrientedBox& box) {
  const Vec2 side = perpendicular(box.axis);
  const Vec2 d = p - box.centre;
  const Vec2 local(d.dot(box.axis), d.dot(side));
  const Vec2 outside(std::abs(local.x()) - box.half.x(), std::abs(local.y()) - box.half.y());
  const Vec2 sign(local.x() < 0 ? -1.0 : 1.0, local.y() < 0 ? -1.0 : 1.0);
  if (outside.x() > 0.0 || outside.y() > 0.0) {
    // Outside: towards the nearest point of the outline, a face or a corner.
    const Vec2 beyond(std::max(outside.x(), 0.0) * sign.x(), std::max(outside.y(), 0.0) * sign.y());
    const double distance = beyond.norm();
    const Vec2 n = beyond / distance;
    return {distance, n.x() * box.axis + n.y() * side};
  }
  // Inside: out through the nearest face.
  if (outside.x() > outside.y()) return {outside.x(), sign.x() * box.axis};
  return {outside.y(), sign.y() * side};
}

SignedDistance signedDistanceToCircle(const Vec2& p, const Vec2& centre, double radius) {
  const Vec2 d = p - centre;
  const double r = d.norm();
  return {r - radius, r > 0.0 ? Vec2(d / r) : Vec2(1.0, 0.0)};
}

}  // namespace formsim::engine
