// The play window's commands: what the keys, the buttons and the script do.
#include "window/play_app.hpp"

#include "core/live_run_saver.hpp"

#include <formsim/render/image.hpp>
#include <formsim/render/video_writer.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <iterator>

namespace formsim::play {

// --- commands -----------------------------------------------------------------------

void PlayApp::status(const std::string& text, bool warning) {
  status_ = text;
  statusWarning_ = warning;
  statusSince_ = std::chrono::steady_clock::now();
  for (LogEntry& e : session_.takeLog()) log_.push_back(std::move(e));
  while (log_.size() > kLogLines) log_.pop_front();
}

void PlayApp::togglePause() {
  if (session_.finished()) {
    status("the run reached its duration: R restarts");
    return;
  }
  paused_ = !paused_;
  accumulator_ = 0.0;
  status(paused_ ? "paused" : "running");
}

void PlayApp::stepOnce() {
  paused_ = true;
  ++stepsRequested_;
}

void PlayApp::setSpeed(double speed) {
  speed_ = std::clamp(speed, 0.1, 32.0);
  char text[48];
  std::snprintf(text, sizeof text, "speed %gx", speed_);
  status(text);
}

void PlayApp::changeSpeed(int direction) {
  const double* begin = std::begin(kSpeeds);
  const double* end = std::end(kSpeeds);
  if (direction > 0) {
    const double* next = std::upper_bound(begin, end, speed_ + 1e-9);
    setSpeed(next == end ? kSpeeds[std::size(kSpeeds) - 1] : *next);
  } else {
    const double* next = std::lower_bound(begin, end, speed_ - 1e-9);
    setSpeed(next == begin ? kSpeeds[0] : *(next - 1));
  }
}

void PlayApp::restart() {
  finishRecording();
  session_.restart();
  history_.clear();
  plotFormation_.clear();
  plotEstimation_.clear();
  accumulator_ = 0.0;
  draggingReference_ = false;
  drawer_.camera().reset();
  runScript(true);
  advanceOne();
  status("restarted from t = 0 without the live actions");
}

void PlayApp::setFollow(bool follow) {
  if (follow == follow_) return;
  follow_ = follow;
  if (follow) {
    camera_.mode = render::CameraMode::kFollow;
    cameraDirty_ = true;
    status("the view follows the team");
    return;
  }
  // Keep what the follow camera shows: its centre, and the width that gives its scale.
  // The width is measured across the drawer's focus area, whose size only a draw knows,
  // so one hidden draw at width 1 m tells it.
  const double ppm = drawer_.camera().pixelsPerMetre();
  camera_.mode = render::CameraMode::kFixed;
  camera_.centre = drawer_.camera().centre();
  camera_.width = 1.0;
  drawer_.setCamera(camera_);
  drawer_.setOptions(draw_);
  std::string error;
  if (surface_.resize(sceneWidth_, sceneHeight_, error)) {
    surface_.bind();
    drawer_.draw(snapshot_, sceneWidth_, sceneHeight_, &history_);
    camera_.width = drawer_.camera().pixelsPerMetre() / ppm;
    // Draw once more with the kept view, so that picking and zooming this frame see it.
    drawer_.setCamera(camera_);
    drawer_.draw(snapshot_, sceneWidth_, sceneHeight_, &history_);
  }
  cameraDirty_ = false;
  sceneDirty_ = true;
  status("fixed view: right-drag pans, the wheel zooms, F follows again");
}

void PlayApp::resetView() {
  follow_ = true;
  camera_.mode = render::CameraMode::kFollow;
  cameraDirty_ = true;
  status("the view follows the team");
}

void PlayApp::apply(const LiveAction& action) {
  const ActionResult result = session_.apply(action);
  status(result.message, !result.ok);
}

void PlayApp::actOnSelection(ActionKind kind) {
  if (selectedRobot_ < 0) {
    status("select a robot first (click it, or Tab)", true);
    return;
  }
  LiveAction action{kind};
  action.robotId = snapshot_.robots[selectedRobot_].id;
  apply(action);
}

void PlayApp::toggleSelectedLink() {
  if (!selectedLink_) {
    status("select a link first (click it, or pick it in the Links list)", true);
    return;
  }
  LiveAction action{session_.linkDropped(*selectedLink_) ? ActionKind::kRestoreLink
                                                         : ActionKind::kDropLink};
  action.link = *selectedLink_;
  apply(action);
}

void PlayApp::selectRobot(int index) {
  selectedRobot_ = index;
  selectedLink_.reset();
}

void PlayApp::selectLink(const LinkRef& link) {
  selectedLink_ = link;
  selectedRobot_ = -1;
}

void PlayApp::clearSelection() {
  selectedRobot_ = -1;
  selectedLink_.reset();
}

void PlayApp::selectNextRobot() {
  const int n = static_cast<int>(snapshot_.robots.size());
  for (int k = 1; k <= n; ++k) {
    const int i = (selectedRobot_ + k + n) % n;
    if (snapshot_.robots[i].present) {
      selectRobot(i);
      return;
    }
  }
}

std::string PlayApp::defaultSavePath() const { return scenario_.name + "-live.toml"; }

void PlayApp::saveScenario(const std::string& file) {
  std::string error;
  if (saveLiveRun(session_, file, error)) {
    status("saved the live run to " + file);
    std::printf("play: saved %s (t = %.2f s, %zu live faults, %zu holds)\n", file.c_str(),
                session_.simulation().time(), session_.liveFaults().size(),
                session_.liveHolds().size());
    std::fflush(stdout);
  } else {
    status("cannot save: " + error, true);
    std::cerr << "formsim play: cannot save: " << error << "\n";
    exitCode_ = 1;
  }
}

void PlayApp::toggleRecording() {
  if (recorder_.active()) {
    finishRecording();
    return;
  }
  LiveRecordingSettings settings;
  settings.width = scenario_.render.width;
  settings.height = scenario_.render.height;
  settings.fps = scenario_.render.fps;
  settings.overwrite = true;
  settings.framesDir = options_.recordFrames;
  settings.videoFile = options_.recordVideo;
  if (settings.framesDir.empty() && settings.videoFile.empty()) {
    // An mp4 when ffmpeg is there, else PNG frames.
    if (!render::findExecutable("ffmpeg").empty()) {
      settings.videoFile = scenario_.name + "-live.mp4";
    } else {
      settings.framesDir = scenario_.name + "-live-frames";
    }
  }
  std::string error;
  if (!recorder_.start(settings, windowGlProc, error)) {
    status("cannot record: " + error, true);
    return;
  }
  status("recording to " + recorder_.describe());
}

void PlayApp::finishRecording() {
  if (!recorder_.active()) return;
  const std::int64_t frames = recorder_.frames();
  std::string error;
  if (recorder_.finish(error)) {
    status("recorded " + std::to_string(frames) + " frames to " + recorder_.describe());
    std::printf("play: recorded %lld frames to %s\n", static_cast<long long>(frames),
                recorder_.describe().c_str());
    std::fflush(stdout);
  } else {
    status("recording failed: " + error, true);
  }
}

void PlayApp::requestScreenshot(const std::string& file) { screenshotRequest_ = file; }

void PlayApp::takeScreenshot() {
  render::Image image;
  surface_.readWindow(fbWidth_, fbHeight_, image);
  std::string error;
  if (render::writePng(screenshotRequest_, image, render::PngOptions{}, error)) {
    status("screenshot " + screenshotRequest_);
  } else {
    status("cannot write " + screenshotRequest_ + ": " + error, true);
    std::cerr << "formsim play: cannot write " << screenshotRequest_ << ": " << error << "\n";
    exitCode_ = 1;
  }
  screenshotRequest_.clear();
}

}  // namespace formsim::play
