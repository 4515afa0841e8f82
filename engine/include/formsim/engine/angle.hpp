#pragma once
// Angles in formsim are radians, kept in (-pi, pi].

#include <numbers>

namespace formsim::engine {

inline constexpr double kPi = std::numbers::pi;

/// Wraps any angle to (-pi, pi] by the remainder of a division by 2 pi.
double foldAngle(double angle);

/// Wraps an angle to (-pi, pi]. Every difference of headings or of formation-state
/// orientations goes through here (docs/spec.md, section 2), so +pi and -pi never disagree.
/// An angle already in range (nearly every one) is returned as it is, which is exactly
/// what foldAngle gives it, without its division.
inline double wrapAngle(double angle) {
  if (angle > -kPi && angle <= kPi) return angle;
  return foldAngle(angle);
}

}  // namespace formsim::engine
