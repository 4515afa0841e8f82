// Named shapes give the hand-computed slots, and the loader hands them to the robots.
#include <formsim/scenarios/formation_shapes.hpp>
#include <formsim/scenarios/loader.hpp>

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <numbers>

namespace formsim::scenarios {
namespace {

using engine::Vec2;
constexpr double kPi = std::numbers::pi;

void expectSlots(const std::vector<Vec2>& actual, const std::vector<Vec2>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(actual[k].x(), expected[k].x(), 1e-12) << "slot " << k;
    EXPECT_NEAR(actual[k].y(), expected[k].y(), 1e-12) << "slot " << k;
  }
}

TEST(FormationShapes, BoxCornersAreAtThreeQuarterPiAndOnAround) {
  const double c = 0.6 * std::cos(kPi / 4);
  expectSlots(
      formationOffsets(FormationShape::kBox, 4, 0.6),
      {{0.6 * std::cos(3 * kPi / 4), 0.6 * std::sin(3 * kPi / 4)}, {c, c}, {c, -c}, {-c, -c}});
}

TEST(FormationShapes, LineRunsAlongYFromTheLeftCentred) {
  expectSlots(formationOffsets(FormationShape::kLine, 3, 0.5), {{0, 0.5}, {0, 0}, {0, -0.5}});
  expectSlots(formationOffsets(FormationShape::kLine, 2, 1.0), {{0, 0.5}, {0, -0.5}});
}

TEST(FormationShapes, WedgeOpensBackwardsFromTheApexAroundItsCentroid) {
  // Before centring: apex (0, 0), then (-a, a), (-a, -a), (-2a, 2a); centroid (-a, a/2).
  const double a = 1.0 * std::cos(kPi / 4);
  expectSlots(formationOffsets(FormationShape::kWedge, 4, 1.0),
              {{a, -a / 2}, {0, a / 2}, {0, -1.5 * a}, {-a, 1.5 * a}});
}

TEST(FormationShapes, CircleStartsAtAngleZero) {
  expectSlots(formationOffsets(FormationShape::kCircle, 4, 2.0),
              {{2, 0}, {0, 2}, {-2, 0}, {0, -2}});
}

TEST(FormationShapes, GridFillsRowsFromTheFrontLeft) {
  EXPECT_EQ(defaultGridColumns(5), 3);
  EXPECT_EQ(defaultGridColumns(9), 3);
  EXPECT_EQ(defaultGridColumns(10), 4);
  // 5 robots, 3 columns, 2 rows, centred on the 2 x 3 block.
  expectSlots(formationOffsets(FormationShape::kGrid, 5, 1.0),
              {{0.5, 1}, {0.5, 0}, {0.5, -1}, {-0.5, 1}, {-0.5, 0}});
  expectSlots(formationOffsets(FormationShape::kGrid, 4, 2.0, 4),
              {{0, 3}, {0, 1}, {0, -1}, {0, -3}});
}

TEST(FormationShapes, LoaderGivesSlotsInRobotOrderAndAnOffsetOverridesOne) {
  const LoadResult result = testing::loadText(R"(
[formation]
shape = "box"
size = 0.6
[team]
count = 4
[[robots]]
id = 3
offset = [1.0, -1.0]
)");
  ASSERT_TRUE(result.ok()) << testing::dump(result);
  const auto& robots = result.scenario->sim.robots;
  const double c = 0.6 * std::cos(kPi / 4);
  EXPECT_NEAR(robots[0].offset.x(), -c, 1e-12);
  EXPECT_NEAR(robots[0].offset.y(), c, 1e-12);
  EXPECT_NEAR(robots[1].offset.x(), c, 1e-12);
  EXPECT_EQ(robots[2].offset, Vec2(1.0, -1.0));
  EXPECT_NEAR(robots[3].offset.y(), -c, 1e-12);
}

TEST(FormationShapes, ABoxOfFiveIsAnError) {
  const LoadResult result = testing::loadText(R"(
[formation]
shape = "box"
[team]
count = 5
)");
  const Diagnostic* d = testing::findDiagnostic(result, "formation.shape");
  ASSERT_NE(d, nullptr) << testing::dump(result);
  EXPECT_EQ(d->where.line, 3);
  EXPECT_EQ(d->message, "a box formation has exactly 4 robots, the team has 5");
  EXPECT_EQ(testing::count(result, Severity::kError), 1) << testing::dump(result);
}

TEST(FormationShapes, ExplicitOffsetsNeedOnePerRobot) {
  const LoadResult result = testing::loadText(R"(
[formation]
shape = "explicit"
offsets = [[0, 0], [1, 0]]
[team]
count = 3
)");
  const Diagnostic* d = testing::findDiagnostic(result, "formation.offsets");
  ASSERT_NE(d, nullptr) << testing::dump(result);
  EXPECT_EQ(d->where.line, 4);
  EXPECT_EQ(d->message, "has 2 offsets for 3 robots (one per robot, in robot order)");
}

TEST(FormationShapes, ARobotWithNoSlotAtAllIsAnError) {
  const LoadResult result = testing::loadText(R"(
[[robots]]
id = 1
role = "leader"
start = [0, 0, 0]
)");
  const Diagnostic* d = testing::findDiagnostic(result, "robots[0]");
  ASSERT_NE(d, nullptr) << testing::dump(result);
  EXPECT_EQ(d->where.line, 2);
  EXPECT_EQ(d->message, "robot 1 has no `offset` and there is no [formation] to give it a slot");
}

}  // namespace
}  // namespace formsim::scenarios
