#include "window/live_recorder.hpp"

namespace formsim::play {

LiveRecorder::LiveRecorder() = default;

LiveRecorder::~LiveRecorder() { abort(); }

bool LiveRecorder::start(const LiveRecordingSettings& settings, render::GlProcLoader loader,
                         std::string& error) {
  abort();
  settings_ = settings;
  settings_.width += settings_.width % 2;  // yuv420p halves both sides
  settings_.height += settings_.height % 2;
  if (!drawerReady_) {
    if (!drawer_.init(loader, error)) return false;
    if (!surface_.init(loader, error)) return false;
    drawerReady_ = true;
  }
  if (!surface_.resize(settings_.width, settings_.height, error)) return false;
  if (!settings_.videoFile.empty()) {
    render::VideoSettings video;
    video.file = settings_.videoFile;
    video.width = settings_.width;
    video.height = settings_.height;
    video.fps = settings_.fps;
    video.overwrite = settings_.overwrite;
    if (!video_.open(video, error)) return false;
  }
  if (!settings_.framesDir.empty()) {
    render::FrameWriterSettings frames;
    frames.dir = settings_.framesDir;
    frames.overwrite = settings_.overwrite;
    frames.workers = 1;  // the window keeps the other core
    if (!frameWriter_.open(frames, error)) {
      video_.abort();
      return false;
    }
  }
  clock_ = render::FrameClock(settings_.fps);
  held_.reset();
  cameraSet_ = false;
  error_.clear();
  frames_ = 0;
  active_ = true;
  return true;
}

bool LiveRecorder::emit(int copies) {
  if (copies <= 0 || !held_) return true;
  if (video_.isOpen() && !video_.push(held_->rgba, copies, error_)) return false;
  if (frameWriter_.isOpen() && !frameWriter_.push(held_, copies, error_)) return false;
  frames_ += copies;
  return true;
}

bool LiveRecorder::draw(const render::CameraSettings& camera, const render::DrawOptions& options,
                        const render::SceneHistory& history) {
  // The camera keeps its follow filter between frames; new settings reset it.
  if (!cameraSet_ || camera.mode != lastCamera_.mode || camera.centre != lastCamera_.centre ||
      camera.width != lastCamera_.width || camera.margin != lastCamera_.margin) {
    drawer_.setCamera(camera);
    lastCamera_ = camera;
    cameraSet_ = true;
  }
  drawer_.setOptions(options);
  surface_.bind();
  drawer_.draw(snapshot_, settings_.width, settings_.height, &history);
  held_ = frameWriter_.isOpen() ? frameWriter_.takeBuffer(settings_.width, settings_.height)
                                : std::make_shared<render::Image>();
  surface_.read(*held_);
  clock_.hold();
  return true;
}

bool LiveRecorder::finish(std::string& error) {
  if (!active_) return true;
  bool ok = error_.empty() && emit(clock_.finish());
  if (!ok) error = error_;
  std::string step;
  if (ok && video_.isOpen() && !video_.finish(step)) {
    ok = false;
    error = step;
  }
  if (ok && frameWriter_.isOpen() && !frameWriter_.finish(step)) {
    ok = false;
    error = step;
  }
  if (!ok) abort();
  active_ = false;
  held_.reset();
  return ok;
}

void LiveRecorder::abort() {
  if (video_.isOpen()) video_.abort();
  if (frameWriter_.isOpen()) frameWriter_.abort();
  active_ = false;
  held_.reset();
}

void LiveRecorder::release() {
  abort();
  if (drawerReady_) {
    drawer_.release();
    surface_.release();
    drawerReady_ = false;
  }
}

std::string LiveRecorder::describe() const {
  std::string out;
  if (!settings_.framesDir.empty()) out += settings_.framesDir.string() + "/";
  if (!settings_.videoFile.empty())
    out += (out.empty() ? "" : " and ") + settings_.videoFile.string();
  return out;
}

}  // namespace formsim::play
