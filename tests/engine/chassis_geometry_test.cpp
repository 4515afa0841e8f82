// Distances between chassis boxes and from points to obstacles (engine/src/chassis_geometry.cpp),
// checked against Box2D's own GJK distance on random boxes.
#include "chassis_geometry.hpp"

#include <formsim/engine/angle.hpp>
#include <formsim/engine/random.hpp>

#include <box2d/b2_distance.h>
#include <box2d/b2_polygon_shape.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace formsim::engine;

namespace {

// The distance Box2D computes between the two boxes as polygons (without their skin).
double box2dDistance(const OrientedBox& a, const OrientedBox& b) {
  b2PolygonShape pa, pb;
  pa.SetAsBox(static_cast<float>(a.half.x()), static_cast<float>(a.half.y()));
  pb.SetAsBox(static_cast<float>(b.half.x()), static_cast<float>(b.half.y()));
  b2DistanceInput input;
  input.proxyA.Set(&pa, 0);
  input.proxyB.Set(&pb, 0);
  input.transformA.Set(b2Vec2(static_cast<float>(a.centre.x()), static_cast<float>(a.centre.y())),
                       static_cast<float>(std::atan2(a.axis.y(), a.axis.x())));
  input.transformB.Set(b2Vec2(static_cast<float>(b.centre.x()), static_cast<float>(b.centre.y())),
                       static_cast<float>(std::atan2(b.axis.y(), b.axis.x())));
  input.useRadii = false;
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);
  return output.distance;
}

// A box at a random heading with its centre within `spread` m of the origin on each axis
// and half extents of 5 to 40 cm (the braced list draws in order, left to right).
OrientedBox randomBox(Random& random, double spread) {
  const double angle = random.uniform(-kPi, kPi);
  return OrientedBox{{random.uniform(-spread, spread), random.uniform(-spread, spread)},
                     {std::cos(angle), std::sin(angle)},
                     {random.uniform(0.05, 0.4), random.uniform(0.05, 0.4)}};
}

}  // namespace

TEST(ChassisGeometry, ChassisBoxSitsBehindTheAxleByItsOffset) {
  const OrientedBox box = chassisBox({1.0, 2.0}, headingAxis(kPi / 2), 0.4, 0.2, 0.1);
  EXPECT_NEAR(box.centre.x(), 1.0, 1e-12);
  EXPECT_NEAR(box.centre.y(), 1.9, 1e-12);
  EXPECT_NEAR(box.axis.y(), 1.0, 1e-12);
  EXPECT_NEAR(circumradius(box), std::hypot(0.2, 0.1), 1e-12);
}

TEST(ChassisGeometry, SideBySideAndCornerToCorner) {
  const OrientedBox a{{0.0, 0.0}, {1.0, 0.0}, {0.5, 0.25}};
  EXPECT_NEAR(boxDistance(a, {{0.0, 1.0}, {1.0, 0.0}, {0.5, 0.25}}), 0.5, 1e-12);
  EXPECT_NEAR(boxDistance(a, {{2.0, 1.5}, {1.0, 0.0}, {0.5, 0.25}}), std::hypot(1.0, 1.0), 1e-12);
  // A plus sign: no corner of either is inside the other, yet they overlap.
  EXPECT_EQ(boxDistance(a, {{0.0, 0.0}, {0.0, 1.0}, {0.5, 0.25}}), 0.0);
}

TEST(ChassisGeometry, BoxDistanceAgreesWithBox2D) {
  Random random = Random::stream(3, StreamPurpose::kSensorNoise, 1);
  int apart = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const OrientedBox a = randomBox(random, 1.0), b = randomBox(random, 1.0);
    const double ours = boxDistance(a, b), theirs = box2dDistance(a, b);
    // Box2D works in float: a few micrometres.
    EXPECT_NEAR(ours, theirs, 2e-5) << "trial " << trial;
    if (ours > 0.0) ++apart;
  }
  EXPECT_GT(apart, 500);
  EXPECT_LT(apart, 1900);  // both overlapping and separate pairs were tried
}

TEST(ChassisGeometry, SeparationAlongCentresIsALowerBoundAndExactSideBySide) {
  // Side by side along an axis, the shadows' gap is the distance itself: 2 - 0.5 - 0.5.
  const OrientedBox a{{0.0, 0.0}, {1.0, 0.0}, {0.5, 0.25}};
  EXPECT_NEAR(separationAlongCentres(a, {{2.0, 0.0}, {1.0, 0.0}, {0.5, 0.25}}), 1.0, 1e-12);
  EXPECT_LT(separationAlongCentres(a, a), 0.0);  // the same centre: no bound at all
  Random random = Random::stream(4, StreamPurpose::kSensorNoise, 2);
  for (int trial = 0; trial < 2000; ++trial) {
    const OrientedBox p = randomBox(random, 2.0), q = randomBox(random, 2.0);
    EXPECT_LE(separationAlongCentres(p, q), boxDistance(p, q) + 1e-12) << "trial " << trial;
    EXPECT_GE(separationAlongCentres(p, q), (q.centre - p.centre).norm() - circumradius(p) - circumradius(q) - 1e-12);
  }
}

TEST(ChassisGeometry, SignedDistanceOutsideInsideAndToCircles) {
  const OrientedBox b{{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.5}};
  SignedDistance s = signedDistance({3.0, 0.0}, b);
  EXPECT_NEAR(s.distance, 2.0, 1e-12);
  EXPECT_NEAR(s.normal.x(), 1.0, 1e-12);
  s = signedDistance({2.0, 1.5}, b);  // beyond a corner
  EXPECT_NEAR(s.distance, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.normal.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.normal.y(), std::sqrt(0.5), 1e-12);
  s = signedDistance({0.5, 0.4}, b);  // inside, nearest the top face
  EXPECT_NEAR(s.distance, -0.1, 1e-12);
  EXPECT_NEAR(s.normal.y(), 1.0, 1e-12);
  const SignedDistance c = signedDistanceToCircle({0.0, 2.0}, {0.0, 0.5}, 0.5);
  EXPECT_NEAR(c.distance, 1.0, 1e-12);
  EXPECT_NEAR(c.normal.y(), 1.0, 1e-12);
}
