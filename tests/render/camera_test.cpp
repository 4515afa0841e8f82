// The camera: fixed views map world to pixels exactly; the follow camera snaps to the
// team first, then glides on simulated time.

#include <formsim/render/camera.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace formsim::render {
namespace {

engine::WorldSnapshot teamAt(double x, double y, double t) {
  engine::WorldSnapshot s;
  s.t = t;
  for (int i = 0; i < 4; ++i) {
    engine::SnapshotRobot r;
    r.pose = {x + (i % 2 ? 0.5 : -0.5), y + (i / 2 ? 0.5 : -0.5), 0.0};
    s.robots.push_back(r);
  }
  s.reference.xi = {x, y, 0.0};
  return s;
}

TEST(CameraTest, FixedViewMapsCentreToTheMiddleAndWidthToTheViewport) {
  CameraSettings settings;
  settings.mode = CameraMode::kFixed;
  settings.centre = {1.0, 2.0};
  settings.width = 4.0;
  Camera camera(settings);
  camera.update(teamAt(0, 0, 0), 400, 200);
  EXPECT_NEAR(camera.pixelsPerMetre(), 100.0, 1e-9);
  const Eigen::Vector2f mid = camera.toPixel({1.0, 2.0});
  EXPECT_FLOAT_EQ(mid.x(), 200.0f);
  EXPECT_FLOAT_EQ(mid.y(), 100.0f);
  const Eigen::Vector2f up = camera.toPixel({1.0, 2.5});  // y up in the world is up on screen
  EXPECT_FLOAT_EQ(up.y(), 50.0f);
  EXPECT_NEAR(camera.toWorld(up).y(), 2.5, 1e-6);
}

TEST(CameraTest, FollowSnapsToTheTeamThenSmoothsOnSimulatedTime) {
  CameraSettings settings;
  settings.smoothing = 1.0;
  settings.margin = 0.5;
  Camera camera(settings);
  camera.update(teamAt(0, 0, 0.0), 800, 400);
  EXPECT_NEAR(camera.centre().x(), 0.0, 1e-9);
  // The team spans 1 m plus bodies plus margins: the whole team is inside the viewport.
  for (const auto& r : teamAt(0, 0, 0.0).robots) {
    const Eigen::Vector2f p = camera.toPixel(r.pose.head<2>());
    EXPECT_GT(p.x(), 0.0f);
    EXPECT_LT(p.x(), 800.0f);
    EXPECT_GT(p.y(), 0.0f);
    EXPECT_LT(p.y(), 400.0f);
  }
  // One time constant later the camera has covered 1 - 1/e of a jump of 2 m.
  camera.update(teamAt(2.0, 0, 1.0), 800, 400);
  EXPECT_NEAR(camera.centre().x(), 2.0 * (1.0 - std::exp(-1.0)), 1e-6);
  camera.reset();
  camera.update(teamAt(2.0, 0, 1.1), 800, 400);
  EXPECT_NEAR(camera.centre().x(), 2.0, 1e-9);
}

TEST(CameraTest, FocusAreaShiftsWhereTheCentreLands) {
  CameraSettings settings;
  settings.mode = CameraMode::kFixed;
  settings.width = 2.0;
  Camera camera(settings);
  camera.update(teamAt(0, 0, 0), 400, 200, FocusArea{100.0f, 0.0f, 100.0f, 0.0f});
  EXPECT_FLOAT_EQ(camera.toPixel({0.0, 0.0}).x(), 200.0f);
  EXPECT_NEAR(camera.pixelsPerMetre(), 100.0, 1e-9);  // 2 m across the 200 px focus area
}

}  // namespace
}  // namespace formsim::render
