// Frames at a fixed rate of simulated time: frame k shows the latest sample at or
// before k / fps, and a run over [0, T] gives floor(T * fps) + 1 frames.

#include <formsim/render/frame_clock.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace formsim::render {
namespace {

struct Played {
  std::vector<double> frameSample;  // the sample time each frame shows
  int rendered = 0;
};

/// Drives the clock as the Recorder does, over samples k * period for k = 0..count-1,
/// finishing at `end` (negative: no end time).
Played play(double fps, double period, int count, double end = -1.0) {
  FrameClock clock(fps);
  Played out;
  double held = -1.0;
  for (int k = 0; k < count; ++k) {
    const double t = k * period;
    for (int n = clock.advance(t); n > 0; --n) {
      out.frameSample.push_back(held);
    }
    if (clock.wants(t)) {
      held = t;
      clock.hold();
      ++out.rendered;
    }
  }
  for (int n = clock.finish(end); n > 0; --n) {
    out.frameSample.push_back(held);
  }
  EXPECT_EQ(clock.frames(), static_cast<std::int64_t>(out.frameSample.size()));
  return out;
}

void expectLatestAtOrBefore(const Played& played, double fps, double period) {
  for (std::size_t k = 0; k < played.frameSample.size(); ++k) {
    const double frameTime = static_cast<double>(k) / fps;
    const double latest = std::floor(frameTime / period + 1e-9) * period;
    EXPECT_NEAR(played.frameSample[k], latest, 1e-9) << "frame " << k;
  }
}

TEST(FrameClockTest, ControllerSamplesSlowerThanFramesRepeatStates) {
  // 20 Hz samples over 2 s (a sample at t = 2 included), 30 fps.
  const Played played = play(30.0, 0.05, 41);
  EXPECT_EQ(played.frameSample.size(), 61u);  // floor(2 * 30) + 1
  expectLatestAtOrBefore(played, 30.0, 0.05);
  EXPECT_EQ(played.rendered, 41);
}

TEST(FrameClockTest, PhysicsSamplesFasterThanFramesAreRenderedOnlyWhenShown) {
  // 100 Hz over 2 s at 30 fps: 61 frames, and about one render per frame, not 201.
  const Played played = play(30.0, 0.01, 201);
  EXPECT_EQ(played.frameSample.size(), 61u);
  expectLatestAtOrBefore(played, 30.0, 0.01);
  EXPECT_LE(played.rendered, 62);
}

TEST(FrameClockTest, SamplesOnFrameTimesMapOneToOne) {
  const Played played = play(20.0, 0.05, 21);  // 1 s at 20 Hz, 20 fps
  ASSERT_EQ(played.frameSample.size(), 21u);
  for (std::size_t k = 0; k < 21; ++k) {
    EXPECT_NEAR(played.frameSample[k], 0.05 * static_cast<double>(k), 1e-12);
  }
}

TEST(FrameClockTest, RunWithoutAFinalSampleOnAFrameTimeStopsBeforeIt) {
  // Last sample at 0.95 s, 10 fps: frames at 0, 0.1, ..., 0.9 -> 10 frames.
  const Played played = play(10.0, 0.05, 20);
  EXPECT_EQ(played.frameSample.size(), 10u);
  expectLatestAtOrBefore(played, 10.0, 0.05);
}

TEST(FrameClockTest, EngineRunsGiveDurationTimesFpsFrames) {
  // The engine records samples at the start of each controller period: 0 .. 59.95 s
  // for a 60 s run. Finished at its duration, the run fills exactly 60 s of video.
  const Played played = play(30.0, 0.05, 1200, 60.0);
  EXPECT_EQ(played.frameSample.size(), 1800u);
  expectLatestAtOrBefore(played, 30.0, 0.05);
  // Stopped early, the same call does not pad to the duration.
  EXPECT_EQ(play(30.0, 0.05, 200, 60.0).frameSample.size(), 299u);  // floor(9.95 * 30) + 1
}

TEST(FrameClockTest, NothingRenderedGivesNoFrames) {
  FrameClock clock(30.0);
  EXPECT_EQ(clock.advance(0.0), 0);
  EXPECT_EQ(clock.finish(), 0);
  EXPECT_EQ(clock.frames(), 0);
}

}  // namespace
}  // namespace formsim::render
