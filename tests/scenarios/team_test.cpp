// [team] generates robots at their slots; [[robots]] entries change or add to them.
#include <formsim/scenarios/loader.hpp>

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <cmath>

namespace formsim::scenarios {
namespace {

using engine::Vec2;

TEST(Team, GeneratesIdsRolesAndStartsAtTheSlots) {
  const LoadResult result = testing::loadText(R"(
[trajectory]
start = [1.0, 2.0]
start_theta = 0.5
[formation]
shape = "line"
size = 1.0
[team]
count = 3
leaders = [2]
follower_kind = "intelligent"
)");
  ASSERT_TRUE(result.ok()) << testing::dump(result);
  const auto& robots = result.scenario->sim.robots;
  ASSERT_EQ(robots.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(robots[k].id, k + 1);
    EXPECT_EQ(robots[k].type.name, "amigobot");
    // The hand point, 0.15 m ahead of the axle, is on the slot of the frame at t = 0.
    const double heading = robots[k].startPose.z();
    EXPECT_DOUBLE_EQ(heading, 0.5);
    const Vec2 hand =
        robots[k].startPose.head<2>() + 0.15 * Vec2(std::cos(heading), std::sin(heading));
    const Vec2 slot = Vec2(1.0, 2.0) + engine::rotation(0.5) * robots[k].offset;
    EXPECT_NEAR((hand - slot).norm(), 0.0, 1e-12) << "robot " << k + 1;
    EXPECT_EQ(robots[k].initialEstimate, engine::FormationState(1.0, 2.0, 0.5));
  }
  EXPECT_EQ(robots[0].role, engine::Role::kIntelligent);
  EXPECT_EQ(robots[1].role, engine::Role::kLeader);
  EXPECT_EQ(robots[2].role, engine::Role::kIntelligent);
}

TEST(Team, TangentTrajectoriesStartFacingTheirDirectionOfTravel) {
  const LoadResult result = testing::loadText(R"(
[trajectory]
kind = "line"
heading = 1.2
orientation = "tangent"
[formation]
shape = "line"
[team]
count = 2
)");
  ASSERT_TRUE(result.ok()) << testing::dump(result);
  EXPECT_NEAR(result.scenario->sim.robots[0].startPose.z(), 1.2, 1e-12);
}

TEST(Team, RobotsEntriesOverrideAndExtendTheTeam) {
  const LoadResult result = testing::loadText(R"(
[formation]
shape = "explicit"
offsets = [[0, 1], [0, 0], [0, -1], [-1, 0]]
[team]
count = 3
[[robots]]
id = 5
start = [-2, 0, 0]
[[robots]]
id = 2
type = "pioneer3dx"
role = "leader"
start = [7, 7, 1]
alpha = 3
)");
  ASSERT_TRUE(result.ok()) << testing::dump(result);
  const ScenarioDef& def = *result.scenario;
  ASSERT_EQ(def.sim.robots.size(), 4u);
  EXPECT_EQ(def.robotIndex(1), 0);
  EXPECT_EQ(def.robotIndex(2), 1);
  EXPECT_EQ(def.robotIndex(3), 2);
  EXPECT_EQ(def.robotIndex(5), 3);
  const engine::RobotDef& two = def.sim.robots[1];
  EXPECT_EQ(two.type.name, "pioneer3dx");
  EXPECT_EQ(two.role, engine::Role::kLeader);
  EXPECT_EQ(two.startPose, Eigen::Vector3d(7, 7, 1));
  EXPECT_DOUBLE_EQ(two.alpha, 3.0);
  EXPECT_EQ(two.offset, Vec2(0, 0));
  EXPECT_EQ(def.sim.robots[3].offset, Vec2(-1, 0));
  EXPECT_EQ(def.sim.robots[3].role, engine::Role::kSimple);
  EXPECT_EQ(def.sim.robots[0].role, engine::Role::kLeader);  // leaders default to [1]
}

TEST(Team, JitterIsSeededAndBounded) {
  const std::string text = R"(
[formation]
shape = "grid"
size = 1.0
[team]
count = 9
start_jitter = 0.05
initial_estimate_jitter = 0.02
)";
  const LoadResult a = testing::loadText(text);
  const LoadResult b = testing::loadText(text);
  const LoadResult c = testing::loadText(text, std::vector<std::string>{"simulation.seed=2"});
  ASSERT_TRUE(a.ok() && b.ok() && c.ok()) << testing::dump(a) << testing::dump(c);
  bool anyDiffers = false;
  for (std::size_t k = 0; k < 9; ++k) {
    const engine::RobotDef& r = a.scenario->sim.robots[k];
    EXPECT_EQ(r.startPose, b.scenario->sim.robots[k].startPose);
    EXPECT_EQ(r.initialEstimate, b.scenario->sim.robots[k].initialEstimate);
    anyDiffers = anyDiffers || r.startPose != c.scenario->sim.robots[k].startPose;
    const Vec2 hand =
        r.startPose.head<2>() + 0.15 * Vec2(std::cos(r.startPose.z()), std::sin(r.startPose.z()));
    EXPECT_LE(std::abs(hand.x() - r.offset.x()), 0.05);
    EXPECT_LE(std::abs(hand.y() - r.offset.y()), 0.05);
    EXPECT_LE(std::abs(r.initialEstimate.x()), 0.02);
    EXPECT_LE(std::abs(r.initialEstimate.y()), 0.02);
    EXPECT_EQ(r.initialEstimate.z(), 0.0);
  }
  EXPECT_TRUE(anyDiffers);
}

TEST(Team, LeadersMustBeTeamIds) {
  const LoadResult result = testing::loadText(R"(
[formation]
shape = "line"
[team]
count = 3
leaders = [1, 4]
)");
  const Diagnostic* d = testing::findDiagnostic(result, "team.leaders[1]");
  ASSERT_NE(d, nullptr) << testing::dump(result);
  EXPECT_EQ(d->where.line, 6);
  EXPECT_EQ(d->message, "unknown robot id 4 (the team's robots are 1..3)");
}

TEST(Team, CountIsRequired) {
  const LoadResult result =
      testing::loadText("[formation]\nshape = \"line\"\n[team]\nleaders = [1]\n");
  const Diagnostic* d = testing::findDiagnostic(result, "team");
  ASSERT_NE(d, nullptr) << testing::dump(result);
  EXPECT_EQ(d->message, "missing required key `count`");
  EXPECT_EQ(d->where.line, 3);
}

}  // namespace
}  // namespace formsim::scenarios
