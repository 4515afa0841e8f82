// The history kept for snapshots that come without one: team errors over time and
// trails that cover the last few simulated seconds.

#include <formsim/render/scene_history.hpp>

#include <gtest/gtest.h>

namespace formsim::render {
namespace {

engine::WorldSnapshot at(double t, double x) {
  engine::WorldSnapshot s;
  s.t = t;
  s.team.formationError = 0.01 * t;
  s.team.estimationError = 0.02 * t;
  s.robots.resize(2);
  s.robots[0].handPoint = {x, 0.0};
  s.robots[1].handPoint = {0.0, x};
  s.robots[1].present = t < 1.0;  // the second robot leaves after 1 s
  return s;
}

TEST(SceneHistoryTest, RecordsTeamErrorsOncePerTime) {
  SceneHistory history(10.0);
  history.record(at(0.0, 0.0));
  history.record(at(0.1, 0.1));
  history.record(at(0.1, 0.2));  // same time again: ignored
  ASSERT_EQ(history.history().t.size(), 2u);
  EXPECT_DOUBLE_EQ(history.history().formationError[1], 0.001);
  EXPECT_DOUBLE_EQ(history.history().estimationError[1], 0.002);
}

TEST(SceneHistoryTest, TrailsCoverTheLastSecondsOnly) {
  SceneHistory history(2.0);
  for (int k = 0; k <= 100; ++k) {
    history.record(at(0.1 * k, 0.1 * k));
  }
  const auto& trail = history.trails()[0];
  ASSERT_FALSE(trail.empty());
  EXPECT_NEAR(trail.back().x(), 10.0, 1e-9);
  // Old points are dropped in chunks, so a little more than 2 s may remain.
  EXPECT_GE(trail.front().x(), 10.0 - 2.0 - 1.0);
  EXPECT_LE(trail.front().x(), 8.0 + 1e-9);
  // A robot that left adds nothing; its old trail ages out like the others.
  EXPECT_TRUE(history.trails()[1].empty());
}

}  // namespace
}  // namespace formsim::render
