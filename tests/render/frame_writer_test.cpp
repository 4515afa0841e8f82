// PNG frames: the right number of decodable files at the right size, written all at once
// (absent until finish, absent after abort), and existing directories respected.

#include "render_test_support.hpp"

#include <formsim/render/frame_writer.hpp>

#include <algorithm>
#include <fstream>

namespace formsim::render {
namespace {

Image gradient(int width, int height, int seed) {
  Image image;
  image.resize(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * width + x) * 4];
      p[0] = static_cast<std::uint8_t>(x * 4 + seed);
      p[1] = static_cast<std::uint8_t>(y * 4);
      p[2] = static_cast<std::uint8_t>(seed * 40);
      p[3] = 255;
    }
  }
  return image;
}

FrameWriterSettings into(const std::filesystem::path& dir) {
  FrameWriterSettings settings;
  settings.dir = dir;
  return settings;
}

std::vector<std::string> listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FrameWriterTest, WritesEveryFrameAsADecodablePngOfTheRequestedSize) {
  testing::ScratchDir scratch;
  FrameWriter writer;
  FrameWriterSettings settings;
  settings.dir = scratch / "frames";
  settings.workers = 2;
  std::string error;
  ASSERT_TRUE(writer.open(settings, error)) << error;
  // Three drawn states covering 2 + 1 + 3 frame times.
  for (auto [seed, copies] : {std::pair{1, 2}, std::pair{2, 1}, std::pair{3, 3}}) {
    std::shared_ptr<Image> frame = writer.takeBuffer(64, 48);
    *frame = gradient(64, 48, seed);
    ASSERT_TRUE(writer.push(frame, copies, error)) << error;
  }
  EXPECT_FALSE(std::filesystem::exists(settings.dir)) << "frames must not appear before finish()";
  ASSERT_TRUE(writer.finish(error)) << error;

  auto names = listing(settings.dir);
  ASSERT_EQ(names.size(), 7u);
  EXPECT_EQ(names.front(), ".formsim-frames") << "the marker that lets --overwrite replace the folder";
  names.erase(names.begin());
  EXPECT_EQ(names.front(), "frame_000000.png");
  EXPECT_EQ(names.back(), "frame_000005.png");
  const int seeds[] = {1, 1, 2, 3, 3, 3};
  for (int k = 0; k < 6; ++k) {
    Image decoded;
    ASSERT_TRUE(readPng(settings.dir / names[static_cast<std::size_t>(k)], decoded, error))
        << error;
    EXPECT_EQ(decoded.width, 64);
    EXPECT_EQ(decoded.height, 48);
    EXPECT_EQ(decoded.rgba, gradient(64, 48, seeds[k]).rgba) << names[static_cast<std::size_t>(k)];
  }
  // No partial directory is left beside it.
  EXPECT_EQ(listing(scratch.path()), std::vector<std::string>{"frames"});
}

TEST(FrameWriterTest, AbortLeavesNoFramesBehind) {
  testing::ScratchDir scratch;
  std::string error;
  {
    FrameWriter writer;
    ASSERT_TRUE(writer.open(into(scratch / "frames"), error)) << error;
    for (int k = 0; k < 5; ++k) {
      ASSERT_TRUE(writer.push(std::make_shared<Image>(gradient(32, 32, k)), 1, error)) << error;
    }
    writer.abort();
  }
  {
    // An unfinished writer that goes out of scope aborts too.
    FrameWriter writer;
    ASSERT_TRUE(writer.open(into(scratch / "frames"), error)) << error;
    ASSERT_TRUE(writer.push(std::make_shared<Image>(gradient(32, 32, 0)), 1, error)) << error;
  }
  EXPECT_TRUE(listing(scratch.path()).empty());
}

TEST(FrameWriterTest, ExistingDirectoryFailsClearlyUnlessOverwriting) {
  testing::ScratchDir scratch;
  const auto dir = scratch / "frames";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "old.txt") << "old";
  std::string error;
  FrameWriter refused;
  EXPECT_FALSE(refused.open(into(dir), error));
  EXPECT_NE(error.find("already exists"), std::string::npos) << error;

  // A folder formsim did not write is never replaced, even when overwriting.
  FrameWriter notOurs;
  FrameWriterSettings settings = into(dir);
  settings.overwrite = true;
  EXPECT_FALSE(notOurs.open(settings, error));
  EXPECT_NE(error.find("is not a frames folder formsim wrote"), std::string::npos) << error;
  EXPECT_TRUE(std::filesystem::exists(dir / "old.txt"));

  std::ofstream(dir / ".formsim-frames") << "frames written by formsim\n";
  FrameWriter writer;
  ASSERT_TRUE(writer.open(settings, error)) << error;
  ASSERT_TRUE(writer.push(std::make_shared<Image>(gradient(16, 16, 0)), 2, error)) << error;
  EXPECT_TRUE(std::filesystem::exists(dir / "old.txt"))
      << "the old frames stay until the new ones are done";
  ASSERT_TRUE(writer.finish(error)) << error;
  EXPECT_EQ(listing(dir), (std::vector<std::string>{".formsim-frames", "frame_000000.png", "frame_000001.png"}));
  EXPECT_EQ(listing(scratch.path()), std::vector<std::string>{"frames"});
}

TEST(FrameWriterTest, RecyclesBuffersOnlyWhenNobodyHoldsThem) {
  testing::ScratchDir scratch;
  FrameWriter writer;
  FrameWriterSettings settings = into(scratch / "frames");
  settings.workers = 1;
  std::string error;
  ASSERT_TRUE(writer.open(settings, error)) << error;
  std::shared_ptr<Image> kept = writer.takeBuffer(8, 8);
  *kept = gradient(8, 8, 1);
  ASSERT_TRUE(writer.push(kept, 1, error)) << error;
  // Pushing the same held image again later must still write its pixels.
  for (int k = 0; k < 20; ++k) {
    std::shared_ptr<Image> other = writer.takeBuffer(8, 8);
    EXPECT_NE(other.get(), kept.get());
    *other = gradient(8, 8, 2);
    ASSERT_TRUE(writer.push(other, 1, error)) << error;
  }
  ASSERT_TRUE(writer.push(kept, 1, error)) << error;
  ASSERT_TRUE(writer.finish(error)) << error;
  Image last;
  ASSERT_TRUE(readPng(settings.dir / "frame_000021.png", last, error)) << error;
  EXPECT_EQ(last.rgba, gradient(8, 8, 1).rgba);
}

TEST(FrameWriterTest, UnwritableDirectoryGivesAnError) {
  std::string error;
  FrameWriter writer;
  EXPECT_FALSE(writer.open(into("/proc/formsim-cannot-write-here/frames"), error));
  EXPECT_FALSE(error.empty());
}

TEST(PngTest, RoundTripsOpaqueAndTransparentImages) {
  testing::ScratchDir scratch;
  Image image = gradient(40, 30, 7);
  image.rgba[3] = 10;  // alpha kept only when asked for
  std::string error;
  PngOptions withAlpha;
  withAlpha.alpha = true;
  ASSERT_TRUE(writePng(scratch / "a.png", image, withAlpha, error)) << error;
  Image back;
  ASSERT_TRUE(readPng(scratch / "a.png", back, error)) << error;
  EXPECT_EQ(back.rgba, image.rgba);
  ASSERT_TRUE(writePng(scratch / "b.png", image, {}, error)) << error;
  ASSERT_TRUE(readPng(scratch / "b.png", back, error)) << error;
  EXPECT_EQ(back.rgba[3], 255);
  EXPECT_FALSE(readPng(scratch / "missing.png", back, error));
  EXPECT_NE(error.find("missing.png"), std::string::npos);
}

}  // namespace
}  // namespace formsim::render
