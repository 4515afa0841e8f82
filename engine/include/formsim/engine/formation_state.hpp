#pragma once
// The formation state xi = (x, y, theta): the pose of the virtual coordinate frame that
// the whole team keeps its formation in (docs/spec.md, section 1).

#include <Eigen/Core>

#include <cmath>

namespace formsim::engine {

/// (x m, y m, theta rad). A plain Eigen vector so that the consensus sums read like the paper.
using FormationState = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

/// a - b with the theta component wrapped to (-pi, pi].
FormationState stateDifference(const FormationState& a, const FormationState& b);

/// The state with its theta component wrapped.
FormationState wrapState(const FormationState& state);

/// Rotation of the plane by `angle` rad.
Eigen::Matrix2d rotation(double angle);

/// S = [[0,-1],[1,0]]: rotation by +pi/2, so that d/dt R(theta) = thetadot * S R(theta).
inline Vec2 perpendicular(const Vec2& v) { return {-v.y(), v.x()}; }

/// (cos phi, sin phi): the unit vector along a heading. Worked out once per pose and
/// passed on, since its cosine and sine are most of what a pose costs to use.
inline Vec2 headingAxis(double heading) {
  double c = std::cos(heading), s = std::sin(heading);
#if defined(__x86_64__) && defined(__GNUC__)
  // GCC gets both from one sincos call, which stores them to memory. Read back as a pair,
  // in one 16-byte load, they cannot be forwarded from the two 8-byte stores: the load
  // waits until every older store has reached the cache, and on several threads some of
  // those wait on lines another core holds (about a tenth of a two-thread step). Taking
  // each into a register on its own reads them as they were stored; the values are the same.
  asm("" : "+x"(c), "+x"(s));
#endif
  return {c, s};
}

}  // namespace formsim::engine
