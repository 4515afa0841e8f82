// The recorder end to end: a synthetic run becomes PNG frames (and an mp4 when ffmpeg is
// installed), frame count set by simulated time, nothing left behind on abort.

#include "render_test_support.hpp"

#include <formsim/render/recorder.hpp>
#include <formsim/render/synthetic_scene.hpp>
#include <formsim/render/video_writer.hpp>

namespace formsim::render {
namespace {

RecorderSettings smallSettings(const testing::ScratchDir& scratch) {
  RecorderSettings settings;
  settings.framesDir = scratch / "frames";
  settings.width = 160;
  settings.height = 90;
  settings.fps = 10.0;
  return settings;
}

/// Runs the synthetic scene for `seconds` at 20 Hz through the recorder.
bool record(Recorder& recorder, double seconds) {
  SyntheticSceneOptions options;
  options.trailSeconds = 1.0;
  for (int k = 0; k * 0.05 <= seconds + 1e-9; ++k) {
    options.t = k * 0.05;
    if (recorder.wants(options.t) && !recorder.addFrame(syntheticSnapshot(options))) {
      return false;
    }
  }
  return true;
}

TEST(RecorderTest, WritesOneFramePerTenthOfASimulatedSecond) {
  ::unsetenv("DISPLAY");
  testing::ScratchDir scratch;
  RecorderSettings settings = smallSettings(scratch);
  const bool video = !findExecutable("ffmpeg").empty();
  if (video) {
    settings.videoFile = scratch / "run.mp4";
  }
  Recorder recorder(settings);
  std::string error;
  ASSERT_TRUE(recorder.open(error)) << error;
  ASSERT_TRUE(record(recorder, 1.5)) << recorder.error();
  ASSERT_TRUE(recorder.finish(error)) << error;
  EXPECT_EQ(recorder.frames(), 16);  // t = 0, 0.1, ..., 1.5
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(settings.framesDir)) {
    if (e.path().extension() != ".png") continue;  // the folder's marker is not a frame
    ++files;
    if (e.path().filename() == "frame_000015.png") {
      Image image;
      ASSERT_TRUE(readPng(e.path(), image, error)) << error;
      EXPECT_EQ(image.width, 160);
      EXPECT_EQ(image.height, 90);
    }
  }
  EXPECT_EQ(files, 16);
  if (video) {
    EXPECT_GT(std::filesystem::file_size(settings.videoFile), 0u);
  }
}

TEST(RecorderTest, AbortLeavesNeitherFramesNorVideo) {
  ::unsetenv("DISPLAY");
  testing::ScratchDir scratch;
  RecorderSettings settings = smallSettings(scratch);
  if (!findExecutable("ffmpeg").empty()) {
    settings.videoFile = scratch / "run.mp4";
  }
  {
    Recorder recorder(settings);
    std::string error;
    ASSERT_TRUE(recorder.open(error)) << error;
    ASSERT_TRUE(record(recorder, 0.5)) << recorder.error();
  }  // destroyed unfinished
  EXPECT_TRUE(std::filesystem::is_empty(scratch.path()));
}

TEST(RecorderTest, NeedsSomewhereToWrite) {
  Recorder recorder(RecorderSettings{});
  std::string error;
  EXPECT_FALSE(recorder.open(error));
  EXPECT_NE(error.find("neither"), std::string::npos) << error;
}

}  // namespace
}  // namespace formsim::render
