// The scene drawer: robots appear at their projected positions in their role colours,
// the rest is floor, and a small frame of the synthetic scene matches a golden image.

#include "render_test_support.hpp"

#include <formsim/render/scene_drawer.hpp>
#include <formsim/render/synthetic_scene.hpp>

#include <cmath>

namespace formsim::render {
namespace {

class SceneDrawerTest : public testing::OffscreenTest {
 protected:
  void SetUp() override {
    width_ = 640;
    height_ = 360;
    OffscreenTest::SetUp();
    std::string error;
    ASSERT_TRUE(drawer_.init(&OffscreenContext::procAddress, error)) << error;
  }
  void TearDown() override { drawer_.release(); }

  static engine::SnapshotRobot robot(int id, engine::Role role, double x, double y,
                                     double heading) {
    engine::SnapshotRobot r;
    r.id = id;
    r.role = role;
    r.pose = {x, y, heading};
    r.handPoint = {x + 0.15 * std::cos(heading), y + 0.15 * std::sin(heading)};
    r.desiredPoint = r.handPoint;
    return r;
  }

  SceneDrawer drawer_;
};

TEST_F(SceneDrawerTest, RobotsShowTheirRoleColourAtTheirProjectedCentres) {
  engine::WorldSnapshot snap;
  snap.robots = {robot(1, engine::Role::kLeader, -1.0, 0.5, 0.0),
                 robot(2, engine::Role::kIntelligent, 1.0, 0.5, 1.0),
                 robot(3, engine::Role::kSimple, 0.0, -0.6, -2.0),
                 robot(4, engine::Role::kSimple, 1.2, -0.6, 0.5)};
  snap.robots[3].alive = false;
  CameraSettings camera;
  camera.mode = CameraMode::kFixed;
  camera.width = 4.0;
  drawer_.setCamera(camera);
  DrawOptions options;
  options.grid = options.labels = options.hud = options.chart = options.legend = false;
  options.referenceFrame = options.estimatedFrames = options.points = options.edges = false;
  drawer_.setOptions(options);
  drawer_.draw(snap, width_, height_);
  const Image image = grab();

  const Palette& palette = drawer_.palette();
  for (const auto& r : snap.robots) {
    const Eigen::Vector2f p = drawer_.camera().toPixel(r.pose.head<2>());
    const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
    if (!r.alive) {
      // A lost robot is grey, crossed out: its body colour shows off the cross.
      const Eigen::Vector2f side =
          drawer_.camera().toPixel(r.pose.head<2>() + engine::Vec2(0.0, 0.1));
      EXPECT_LE(testing::colourDistance(image, static_cast<int>(side.x()),
                                        static_cast<int>(side.y()), palette.lost),
                2)
          << "robot " << r.id;
      EXPECT_LE(testing::colourDistance(image, x, y, palette.lostMark), 40) << "robot " << r.id;
      continue;
    }
    EXPECT_LE(testing::colourDistance(image, x, y, palette.role(r.role)), 2) << "robot " << r.id;
  }
  // Away from every robot: floor, inside the default arena.
  EXPECT_LE(testing::colourDistance(image, 10, 10, palette.floor), 1);
  EXPECT_LE(testing::colourDistance(image, 320, 180, palette.floor), 1);
}

TEST_F(SceneDrawerTest, HudTitleIsWrittenInInk) {
  engine::WorldSnapshot snap = syntheticSnapshot();
  drawer_.draw(snap, width_, height_);
  const Image image = grab();
  // The HUD title sits at the card's top-left: at 360 px high the UI scale is 0.5.
  int ink = 0;
  for (int y = 10; y < 26; ++y) {
    for (int x = 12; x < 120; ++x) {
      ink += testing::colourDistance(image, x, y, drawer_.palette().ink) < 60;
    }
  }
  EXPECT_GT(ink, 30);
}

TEST_F(SceneDrawerTest, DrawsWithoutRobotsOrHistory) {
  engine::WorldSnapshot empty;
  drawer_.draw(empty, width_, height_);
  const Image image = grab();
  EXPECT_EQ(image.width, width_);
}

/// Mean absolute difference per channel, in 8-bit steps.
double meanDifference(const Image& a, const Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) {
      continue;
    }
    sum += std::abs(static_cast<int>(a.rgba[i]) - static_cast<int>(b.rgba[i]));
  }
  return sum / (static_cast<double>(a.rgba.size()) * 0.75);
}

class GoldenTest : public testing::OffscreenTest {};

TEST_F(GoldenTest, SyntheticBoxFrameMatchesTheGoldenImage) {
  // 320 x 180 with every layer on. FORMSIM_UPDATE_GOLDEN=1 rewrites the golden file.
  SceneDrawer drawer;
  std::string error;
  ASSERT_TRUE(drawer.init(&OffscreenContext::procAddress, error)) << error;
  CameraSettings camera;
  camera.mode = CameraMode::kFixed;
  camera.centre = {0.05, 0.3};
  camera.width = 3.6;
  drawer.setCamera(camera);
  drawer.draw(syntheticSnapshot(), width_, height_);
  const Image image = grab();
  drawer.release();

  const std::filesystem::path golden =
      std::filesystem::path(FORMSIM_TEST_DATA_DIR) / "render" / "golden_box_320x180.png";
  const char* update = std::getenv("FORMSIM_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    std::filesystem::create_directories(golden.parent_path());
    PngOptions png;
    png.compressionLevel = 9;
    ASSERT_TRUE(writePng(golden, image, png, error)) << error;
    GTEST_SKIP() << "golden image rewritten: " << golden;
  }
  Image expected;
  ASSERT_TRUE(readPng(golden, expected, error))
      << error << " (run with FORMSIM_UPDATE_GOLDEN=1 to create it)";
  ASSERT_EQ(expected.width, image.width);
  ASSERT_EQ(expected.height, image.height);
  const double difference = meanDifference(image, expected);
  const auto actual = std::filesystem::temp_directory_path() / "golden_box_320x180.actual.png";
  // Tolerance for rasteriser and font-hinting differences between Mesa and FreeType
  // versions. For scale: the camera moved by 2 cm (under 2 px) gives about 4, the scene
  // half a second later about 2.5.
  EXPECT_LT(difference, 1.0) << "mean difference " << difference
                             << " per channel; this frame is in " << actual
                             << "; if the change is intended, rerun with FORMSIM_UPDATE_GOLDEN=1";
  if (difference >= 1.0) {
    writePng(actual, image, {}, error);
  }
}

}  // namespace
}  // namespace formsim::render
