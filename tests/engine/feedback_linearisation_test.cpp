// Feedback linearisation of the unicycle about its hand point (docs/spec.md, section 4).
#include "feedback_linearisation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace formsim::engine;

namespace {

// The exact unicycle x' = v cos phi, y' = v sin phi, phi' = omega over time t (any sign).
Eigen::Vector3d unicycle(const Eigen::Vector3d& pose, const UnicycleCommand& c, double t) {
  const double phi = pose.z();
  if (std::abs(c.omega) < 1e-12)
    return {pose.x() + c.v * t * std::cos(phi), pose.y() + c.v * t * std::sin(phi), phi};
  const double phiT = phi + c.omega * t;
  const double radius = c.v / c.omega;
  return {pose.x() + radius * (std::sin(phiT) - std::sin(phi)), pose.y() - radius * (std::cos(phiT) - std::cos(phi)),
          phiT};
}

}  // namespace

TEST(FeedbackLinearisation, HandPointIsDAheadOfTheAxle) {
  // (1, 2, pi/3), d = 0.15: (1 + 0.15 * 0.5, 2 + 0.15 * 0.8660) = (1.075, 2.129904).
  const Vec2 r = handPoint({1.0, 2.0, std::acos(-1.0) / 3}, 0.15);
  EXPECT_NEAR(r.x(), 1.075, 1e-12);
  EXPECT_NEAR(r.y(), 2.0 + 0.15 * std::sqrt(3.0) / 2, 1e-12);
}

TEST(FeedbackLinearisation, HandComputedUnicycleCommands) {
  // u = (0.3, 0.4), d = 0.15. Heading 0: v = 0.3, omega = 0.4 / 0.15 = 2.6667.
  // Heading pi/2: v = 0.4, omega = -0.3 / 0.15 = -2.
  const UnicycleCommand a = lineariseHandPoint(Vec2(0.3, 0.4), headingAxis(0.0), 0.15);
  EXPECT_NEAR(a.v, 0.3, 1e-15);
  EXPECT_NEAR(a.omega, 0.4 / 0.15, 1e-14);
  const UnicycleCommand b = lineariseHandPoint(Vec2(0.3, 0.4), headingAxis(std::acos(-1.0) / 2), 0.15);
  EXPECT_NEAR(b.v, 0.4, 1e-15);
  EXPECT_NEAR(b.omega, -2.0, 1e-14);
}

TEST(FeedbackLinearisation, IdealUnicycleMovesHandPointAtU) {
  // For several headings, integrate the exact unicycle dt = 1e-4 s forwards and backwards
  // from the pose and take the central difference of the hand point: O(dt^2) = 1e-8 from u.
  const double d = 0.15, dt = 1e-4;
  const Vec2 u(0.2, -0.35);
  for (double phi : {0.0, 0.5, 1.7, -2.5, 3.1, -3.14159}) {
    const Eigen::Vector3d pose(0.3, -1.2, phi);
    const UnicycleCommand c = lineariseHandPoint(u, headingAxis(phi), d);
    const Vec2 velocity =
        (handPoint(unicycle(pose, c, dt), d) - handPoint(unicycle(pose, c, -dt), d)) / (2 * dt);
    EXPECT_NEAR(velocity.x(), u.x(), 1e-6) << phi;
    EXPECT_NEAR(velocity.y(), u.y(), 1e-6) << phi;
  }
}

TEST(FeedbackLinearisation, WheelSpeedsRoundTripWithoutSaturation) {
  // v = 0.5, omega = 2, b = 0.26: left = 0.5 - 0.26 = 0.24, right = 0.76 (under 1 m/s).
  const WheelSpeeds w = wheelSpeeds({0.5, 2.0}, 0.26, 1.0);
  EXPECT_NEAR(w.left, 0.24, 1e-15);
  EXPECT_NEAR(w.right, 0.76, 1e-15);
  EXPECT_NEAR((w.left + w.right) / 2, 0.5, 1e-15);
  EXPECT_NEAR((w.right - w.left) / 0.26, 2.0, 1e-14);
}

TEST(FeedbackLinearisation, WheelSpeedsSaturateTogetherPreservingTheRatio) {
  // v = 0.9, omega = 3: left 0.9 - 0.39 = 0.51, right 1.29 > 1. Scaled by 1 / 1.29:
  // right 1, left 0.51 / 1.29 = 0.395349; the turning radius v / omega = 0.3 m is kept.
  const WheelSpeeds w = wheelSpeeds({0.9, 3.0}, 0.26, 1.0);
  EXPECT_NEAR(w.right, 1.0, 1e-15);
  EXPECT_NEAR(w.left, 0.51 / 1.29, 1e-15);
  EXPECT_NEAR(w.left / w.right, 0.51 / 1.29, 1e-15);
  const double v = (w.left + w.right) / 2, omega = (w.right - w.left) / 0.26;
  EXPECT_NEAR(v / omega, 0.3, 1e-12);
  // Backwards and turning on the spot saturate the same way.
  const WheelSpeeds back = wheelSpeeds({-1.5, 0.0}, 0.26, 1.0);
  EXPECT_NEAR(back.left, -1.0, 1e-15);
  EXPECT_NEAR(back.right, -1.0, 1e-15);
  const WheelSpeeds spin = wheelSpeeds({0.0, 10.0}, 0.26, 0.5);  // +-1.3 -> +-0.5
  EXPECT_NEAR(spin.left, -0.5, 1e-15);
  EXPECT_NEAR(spin.right, 0.5, 1e-15);
}
