#pragma once
// Distances between the shapes that collide: chassis (oriented boxes), obstacles (boxes
// and circles) and points. Exact, in double, for the collision accounting and the safety
// layer; Box2D is not asked, so these stay plain functions that a test can check alone.

#include <formsim/engine/formation_state.hpp>

namespace formsim::engine {

/// A rectangle: its centre, the unit vector of its first axis, and its half extents
/// along that axis and the perpendicular one.
struct OrientedBox {
  Vec2 centre{0.0, 0.0};
  Vec2 axis{1.0, 0.0};
  Vec2 half{0.5, 0.5};
};

/// The chassis of a robot whose axle centre is at `axle`, heading along `axis`
/// (headingAxis of its heading), with the chassis centre `axleOffset` behind the axle
/// (RobotTypeDef's convention).
OrientedBox chassisBox(const Vec2& axle, const Vec2& axis, double length, double width, double axleOffset);

/// The radius of the smallest circle about the box's centre that holds it.
double circumradius(const OrientedBox& box);

/// Whether the two boxes overlap (separating axes; touching counts as overlapping).
bool boxesOverlap(const OrientedBox& a, const OrientedBox& b);

/// The distance between the outlines of two boxes; 0 when they overlap.
double boxDistance(const OrientedBox& a, const OrientedBox& b);

/// How far apart the boxes' shadows are on the line through their centres (negative when
/// the shadows overlap): a lower bound on boxDistance, and for boxes side by side a much
/// closer one than the distance of their circumcircles.
double separationAlongCentres(const OrientedBox& a, const OrientedBox& b);

/// Signed distance from a point to a shape (negative inside), and the unit outward
/// direction in which it grows fastest there.
struct SignedDistance {
  double distance = 0.0;  ///< m
  Vec2 normal{1.0, 0.0};
};
SignedDistance signedDistance(const Vec2& p, const OrientedBox& box);
SignedDistance signedDistanceToCircle(const Vec2& p, const Vec2& centre, double radius);

}  // namespace formsim::engine
