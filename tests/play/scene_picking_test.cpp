#include "core/scene_picking.hpp"

#include <gtest/gtest.h>

namespace formsim::play {
namespace {

engine::WorldSnapshot twoRobots() {
  engine::WorldSnapshot s;
  s.robots.resize(2);
  s.robots[0].id = 7;
  s.robots[0].pose = {0.0, 0.0, 0.0};
  s.robots[1].id = 9;
  s.robots[1].pose = {2.0, 0.0, 0.0};
  s.edges.push_back({0, 1, engine::GraphKind::kEstimation, engine::LinkStatus::kUp});
  s.edges.push_back({1, 0, engine::GraphKind::kControl, engine::LinkStatus::kUp});
  s.reference.xi = {1.0, 1.0, 0.0};
  return s;
}

TEST(ScenePicking, ARobotUnderThePoint) {
  const engine::WorldSnapshot s = twoRobots();
  const Pick p = pickAt(s, {2.1, 0.05}, {0.02, 0.0, true});
  ASSERT_EQ(p.kind, Pick::Kind::kRobot);
  EXPECT_EQ(p.robot, 1);
}

TEST(ScenePicking, TheStraightControlLinkAndTheBowedEstimationLink) {
  const engine::WorldSnapshot s = twoRobots();
  // The control link 9 -> 7 runs straight along y = 0.
  Pick p = pickAt(s, {1.0, 0.01}, {0.05, 0.0, true});
  ASSERT_EQ(p.kind, Pick::Kind::kLink);
  EXPECT_EQ(p.link, (LinkRef{9, 7, engine::GraphKind::kControl}));
  // The estimation link 7 -> 9 bows to the right of its direction: below, by 0.16 * 2 / 2 at the
  // middle.
  p = pickAt(s, {1.0, -0.16}, {0.03, 0.0, true});
  ASSERT_EQ(p.kind, Pick::Kind::kLink);
  EXPECT_EQ(p.link, (LinkRef{7, 9, engine::GraphKind::kEstimation}));
  // Hidden links are not picked.
  EXPECT_EQ(pickAt(s, {1.0, 0.01}, {0.05, 0.0, false}).kind, Pick::Kind::kNone);
}

TEST(ScenePicking, TheReferenceHandleComesFirst) {
  const engine::WorldSnapshot s = twoRobots();
  EXPECT_EQ(pickAt(s, {1.02, 1.0}, {0.01, 0.05, true}).kind, Pick::Kind::kReference);
  EXPECT_EQ(pickAt(s, {1.02, 1.0}, {0.01, 0.0, true}).kind, Pick::Kind::kNone);
}

TEST(ScenePicking, AbsentRobotsAreNotThere) {
  engine::WorldSnapshot s = twoRobots();
  s.robots[1].present = false;
  EXPECT_EQ(pickAt(s, {2.0, 0.0}, {0.02, 0.0, true}).kind, Pick::Kind::kNone);
}

}  // namespace
}  // namespace formsim::play
