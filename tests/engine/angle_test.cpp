// wrapAngle and the formation-state helpers (docs/spec.md, section 2: every theta difference is
// wrapped to (-pi, pi]).
#include <formsim/engine/angle.hpp>
#include <formsim/engine/formation_state.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace formsim::engine;

TEST(WrapAngle, ResultIsInHalfOpenRangeAndEquivalent) {
  // A sweep over [-50, 50] rad in steps of 0.0137 rad: each result is in (-pi, pi] and
  // differs from the input by a whole number of turns.
  for (double a = -50.0; a <= 50.0; a += 0.0137) {
    const double w = wrapAngle(a);
    EXPECT_GT(w, -kPi) << a;
    EXPECT_LE(w, kPi) << a;
    const double turns = (a - w) / (2 * kPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-12) << a;
  }
}

TEST(WrapAngle, ShortcutForAnglesInRangeIsTheGeneralFoldBitForBit) {
  // wrapAngle returns an in-range angle untouched; the general fold must give the very
  // same bits there, or digests would depend on which path ran.
  for (double a = -4.0; a <= 4.0; a += 0.00731) EXPECT_EQ(wrapAngle(a), foldAngle(a)) << a;
  for (double a : {kPi, -kPi, std::nextafter(kPi, 0.0), std::nextafter(-kPi, 0.0), std::nextafter(kPi, 4.0),
                   std::nextafter(-kPi, -4.0), 0.0, -0.0, 1e-300}) {
    EXPECT_EQ(wrapAngle(a), foldAngle(a)) << a;
  }
}

TEST(WrapAngle, PlusPiStaysAndMinusPiFoldsOntoPlusPi) {
  EXPECT_EQ(wrapAngle(kPi), kPi);
  EXPECT_EQ(wrapAngle(-kPi), kPi);  // the half-open range excludes -pi
  EXPECT_EQ(wrapAngle(0.0), 0.0);
  // Just inside either end stays put.
  EXPECT_EQ(wrapAngle(kPi - 1e-9), kPi - 1e-9);
  EXPECT_EQ(wrapAngle(-kPi + 1e-9), -kPi + 1e-9);
  // -3 pi (as a double, exactly 3 * kPi) is -pi + a whole turn: it lands on +pi.
  EXPECT_NEAR(wrapAngle(-3.0 * kPi), kPi, 1e-12);
  EXPECT_GT(wrapAngle(-3.0 * kPi), 0.0);
}

TEST(WrapAngle, LargeMultiplesOfTwoPi) {
  // 0.5 + 1000 turns -> 0.5; -0.5 - 10^6 turns -> -0.5 (2 pi 10^6 ~ 6.3e6 carries an
  // ulp of about 1e-9, so the answer is good to a few ulps of that).
  EXPECT_NEAR(wrapAngle(0.5 + 2 * kPi * 1000), 0.5, 1e-11);
  EXPECT_NEAR(wrapAngle(-0.5 - 2 * kPi * 1e6), -0.5, 1e-8);
  // 7 pi / 2 = 3 pi / 2 + a turn = -pi / 2.
  EXPECT_NEAR(wrapAngle(3.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-3.5 * kPi), 0.5 * kPi, 1e-12);
}

TEST(StateDifference, WrapsThetaAcrossPi) {
  // (1, 2, 3.1) - (0.5, -1, -3.1) = (0.5, 3, 6.2 - 2 pi) = (0.5, 3, -0.0831853...).
  const FormationState d = stateDifference({1.0, 2.0, 3.1}, {0.5, -1.0, -3.1});
  EXPECT_DOUBLE_EQ(d.x(), 0.5);
  EXPECT_DOUBLE_EQ(d.y(), 3.0);
  EXPECT_NEAR(d.z(), 6.2 - 2 * kPi, 1e-12);
  EXPECT_LT(d.z(), 0.0);
  // And the other way round: -3.1 - 3.1 = -6.2 -> 2 pi - 6.2 = +0.0831853.
  EXPECT_NEAR(stateDifference({0, 0, -3.1}, {0, 0, 3.1}).z(), 2 * kPi - 6.2, 1e-12);
}

TEST(WrapState, WrapsOnlyTheta) {
  const FormationState s = wrapState({7.0, -8.0, 4.0});
  EXPECT_EQ(s.x(), 7.0);
  EXPECT_EQ(s.y(), -8.0);
  EXPECT_NEAR(s.z(), 4.0 - 2 * kPi, 1e-12);
}

TEST(Rotation, QuarterTurnAndPerpendicular) {
  // R(pi/2) (1, 0) = (0, 1); S (1, 2) = (-2, 1).
  const Vec2 r = rotation(kPi / 2) * Vec2(1.0, 0.0);
  EXPECT_NEAR(r.x(), 0.0, 1e-15);
  EXPECT_NEAR(r.y(), 1.0, 1e-15);
  EXPECT_EQ(perpendicular(Vec2(1.0, 2.0)), Vec2(-2.0, 1.0));
}

TEST(Rotation, DerivativeIsSTimesR) {
  // d/dt R(theta) v = thetadot S R(theta) v: central difference at theta = 0.7,
  // v = (0.3, -0.4), thetadot = 1.
  const Vec2 v(0.3, -0.4);
  const double theta = 0.7, h = 1e-6;
  const Vec2 numeric = (rotation(theta + h) * v - rotation(theta - h) * v) / (2 * h);
  const Vec2 analytic = perpendicular(rotation(theta) * v);
  EXPECT_NEAR((numeric - analytic).norm(), 0.0, 1e-9);
}
