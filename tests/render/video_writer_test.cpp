// The mp4 writer: a short video through the real ffmpeg when it is installed, and clear
// errors when it is not or when the request cannot work.

#include "render_test_support.hpp"

#include <formsim/render/video_writer.hpp>

#include <fstream>

namespace formsim::render {
namespace {

std::vector<std::uint8_t> solidFrame(int width, int height, std::uint8_t shade) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4, shade);
  for (std::size_t i = 3; i < rgba.size(); i += 4) {
    rgba[i] = 255;
  }
  return rgba;
}

TEST(VideoWriterTest, WritesAShortMp4WhenFfmpegIsInstalled) {
  if (findExecutable("ffmpeg").empty()) {
    GTEST_SKIP() << "ffmpeg is not on PATH";
  }
  testing::ScratchDir scratch;
  VideoSettings settings;
  settings.file = scratch / "run.mp4";
  settings.width = 64;
  settings.height = 48;
  settings.fps = 10;
  VideoWriter video;
  std::string error;
  ASSERT_TRUE(video.open(settings, error)) << error;
  for (int k = 0; k < 10; ++k) {
    ASSERT_TRUE(
        video.push(solidFrame(64, 48, static_cast<std::uint8_t>(k * 20)), k == 9 ? 3 : 1, error))
        << error;
  }
  EXPECT_FALSE(std::filesystem::exists(settings.file));
  ASSERT_TRUE(video.finish(error)) << error;
  EXPECT_EQ(video.framesWritten(), 12);
  ASSERT_TRUE(std::filesystem::exists(settings.file));
  EXPECT_GT(std::filesystem::file_size(settings.file), 0u);
  EXPECT_FALSE(std::filesystem::exists(scratch / "run.partial.mp4"));
}

TEST(VideoWriterTest, MissingFfmpegBinaryGivesAClearError) {
  testing::ScratchDir scratch;
  VideoSettings settings;
  settings.file = scratch / "run.mp4";
  settings.ffmpeg = "/nonexistent/bin/ffmpeg";
  VideoWriter video;
  std::string error;
  EXPECT_FALSE(video.open(settings, error));
  EXPECT_NE(error.find("ffmpeg not found"), std::string::npos) << error;
  EXPECT_NE(error.find("/nonexistent/bin/ffmpeg"), std::string::npos) << error;

  settings.ffmpeg = "formsim-no-such-ffmpeg";
  EXPECT_FALSE(video.open(settings, error));
  EXPECT_NE(error.find("not found on PATH"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(settings.file));
}

TEST(VideoWriterTest, OddSizesAndExistingFilesAreRefused) {
  testing::ScratchDir scratch;
  VideoSettings settings;
  settings.file = scratch / "run.mp4";
  settings.width = 65;
  VideoWriter video;
  std::string error;
  EXPECT_FALSE(video.open(settings, error));
  EXPECT_NE(error.find("even"), std::string::npos) << error;

  std::ofstream(settings.file) << "x";
  settings.width = 64;
  EXPECT_FALSE(video.open(settings, error));
  EXPECT_NE(error.find("already exists"), std::string::npos) << error;
}

TEST(VideoWriterTest, FfmpegFailureQuotesItsMessages) {
  if (findExecutable("ffmpeg").empty()) {
    GTEST_SKIP() << "ffmpeg is not on PATH";
  }
  testing::ScratchDir scratch;
  VideoSettings settings;
  settings.file = scratch / "run.mp4";
  settings.width = 64;
  settings.height = 48;
  settings.preset = "no-such-preset";  // x264 refuses it once the first frame arrives
  VideoWriter video;
  std::string error;
  ASSERT_TRUE(video.open(settings, error)) << error;
  for (int k = 0; k < 5; ++k) {
    video.push(solidFrame(64, 48, 0), 1, error);
  }
  EXPECT_FALSE(video.finish(error));
  EXPECT_NE(error.find("ffmpeg"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(settings.file));
  EXPECT_FALSE(std::filesystem::exists(scratch / "run.partial.mp4"));
}

}  // namespace
}  // namespace formsim::render
