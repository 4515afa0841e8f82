// The canvas and its renderer: shapes land where asked with their colour, edges are
// anti-aliased, and text from the glyph atlas shows up inside its box.

#include "canvas.hpp"
#include "canvas_renderer.hpp"
#include "font_atlas.hpp"
#include "render_test_support.hpp"

#include <formsim/render/scene_drawer.hpp>

namespace formsim::render {
namespace {

class CanvasTest : public testing::OffscreenTest {
 protected:
  void SetUp() override {
    OffscreenTest::SetUp();
    std::string error;
    ASSERT_TRUE(atlas_.open(defaultFontDirs(), error)) << error;
    ASSERT_TRUE(renderer_.init(&OffscreenContext::procAddress, error)) << error;
    canvas_.reset(width_, height_, kWhite);
  }
  void TearDown() override { renderer_.release(); }

  static constexpr Color kWhite = Color::hex(0xFFFFFF);
  FontAtlas atlas_;
  Canvas canvas_{&atlas_};
  CanvasRenderer renderer_;
};

TEST_F(CanvasTest, FilledShapesHaveTheirColourInsideAndBackgroundOutside) {
  const Color red = Color::hex(0xD63B2F), blue = Color::hex(0x1F5FBF);
  canvas_.rect({20, 20}, {80, 60}, red, 6.0f);
  canvas_.disc({200, 90}, 30.0f, blue);
  renderer_.render(canvas_);
  const Image image = grab();
  EXPECT_LE(testing::colourDistance(image, 50, 40, red), 1);
  EXPECT_LE(testing::colourDistance(image, 200, 90, blue), 1);
  EXPECT_LE(testing::colourDistance(image, 10, 10, kWhite), 0);
  EXPECT_LE(testing::colourDistance(image, 300, 170, kWhite), 0);
}

TEST_F(CanvasTest, EdgesAreAntialiased) {
  // A disc's rim has pixels between the two colours, not a hard step.
  canvas_.disc({160, 90}, 40.3f, Color::hex(0x000000));
  renderer_.render(canvas_);
  const Image image = grab();
  int partial = 0;
  for (int x = 110; x < 160; ++x) {
    const int v = image.pixel(x, 90)[0];
    if (v > 10 && v < 245) {
      ++partial;
    }
  }
  EXPECT_GE(partial, 1);
  EXPECT_LE(partial, 3);
}

TEST_F(CanvasTest, TextRendersInsideItsBox) {
  const Color ink = Color::hex(0x1E2631);
  const float width = canvas_.text({40, 100}, "Formation 1.23 cm", {20.0f, ink});
  ASSERT_GT(width, 100.0f);
  renderer_.render(canvas_);
  const Image image = grab();
  int inked = 0, stray = 0;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const bool dark = testing::colourDistance(image, x, y, ink) < 40;
      const bool inBox =
          x >= 38 && x <= 42 + static_cast<int>(width) && y >= 100 - 22 && y <= 100 + 6;
      if (dark && inBox) {
        ++inked;
      }
      if (image.pixel(x, y)[0] < 250 && !inBox) {
        ++stray;
      }
    }
  }
  EXPECT_GT(inked, 100);
  EXPECT_EQ(stray, 0);
}

TEST_F(CanvasTest, MeasureMatchesLayoutAndGrowsWithSize) {
  const float small = canvas_.measure("frame 000120", 12.0f);
  const float large = canvas_.measure("frame 000120", 24.0f);
  EXPECT_GT(small, 40.0f);
  EXPECT_NEAR(large / small, 2.0f, 0.25f);
  EXPECT_FLOAT_EQ(canvas_.text({0, 20}, "frame 000120", {12.0f, Color::hex(0)}), small);
}

TEST_F(CanvasTest, ClipRectangleHidesShapesOutsideIt) {
  canvas_.setClip({0, 0, 100, 180});
  canvas_.rect({0, 0}, {320, 180}, Color::hex(0x000000));
  canvas_.setClip({});
  renderer_.render(canvas_);
  const Image image = grab();
  EXPECT_LE(testing::colourDistance(image, 50, 90, Color::hex(0x000000)), 0);
  EXPECT_LE(testing::colourDistance(image, 200, 90, kWhite), 0);
}

TEST(FontAtlasTest, DecodesUtf8AndBakesGreekLetters) {
  std::string_view text = "ξd→";
  std::size_t i = 0;
  EXPECT_EQ(nextCodepoint(text, i), U'ξ');
  EXPECT_EQ(nextCodepoint(text, i), U'd');
  EXPECT_EQ(nextCodepoint(text, i), U'→');
  EXPECT_EQ(i, text.size());
  std::string_view broken = "\xE2\x86";
  i = 0;
  EXPECT_EQ(nextCodepoint(broken, i), 0xFFFDu);

  FontAtlas atlas;
  std::string error;
  ASSERT_TRUE(atlas.open(defaultFontDirs(), error)) << error;
  const Glyph& xi = atlas.glyph(FontFace::kRegular, 16, U'ξ');
  EXPECT_GT(xi.width, 0);
  EXPECT_GT(xi.advance, 0.0f);
}

TEST(FontAtlasTest, MissingFontNamesTheFoldersSearched) {
  // The atlas searches exactly the folders it is given (defaultFontDirs() adds the
  // system's), so folders without the font fail, and the message says where it looked.
  FontAtlas atlas;
  std::string error;
  EXPECT_FALSE(atlas.open({"/nonexistent/fonts", FORMSIM_TEST_DATA_DIR}, error));
  EXPECT_NE(error.find("/nonexistent/fonts"), std::string::npos) << error;
  EXPECT_NE(error.find(FORMSIM_TEST_DATA_DIR), std::string::npos) << error;
  EXPECT_NE(error.find("fonts-dejavu-core"), std::string::npos) << error;
}

}  // namespace
}  // namespace formsim::render
