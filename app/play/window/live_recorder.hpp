#pragma once
// Records the live run to PNG frames and/or an mp4 while the window plays it. Frames are
// drawn in the window's own GL context, by a second scene drawer into an off-screen
// framebuffer of a fixed size, and read back with glReadPixels into render's
// FrameWriter / VideoWriter; render::FrameClock picks which samples become frames, one
// per 1/fps of simulated time, as `formsim run --frames/--video` does. (render::Recorder
// is not used: it draws in an OSMesa context of its own, which would have to be made
// current on the window's thread between window frames; see docs/play.md.)

#include "window/gl_surface.hpp"

#include <formsim/engine/snapshot.hpp>
#include <formsim/render/frame_clock.hpp>
#include <formsim/render/frame_writer.hpp>
#include <formsim/render/scene_drawer.hpp>
#include <formsim/render/scene_history.hpp>
#include <formsim/render/video_writer.hpp>

#include <filesystem>
#include <memory>
#include <string>

namespace formsim::play {

struct LiveRecordingSettings {
  std::filesystem::path framesDir;  ///< PNG frames; empty: none
  std::filesystem::path videoFile;  ///< mp4; empty: none
  int width = 1280, height = 720;   ///< px, made even
  double fps = 30.0;                ///< frames per simulated second
  bool overwrite = false;
};

class LiveRecorder {
 public:
  LiveRecorder();
  ~LiveRecorder();  ///< an unfinished recording is aborted

  /// Starts writing; the window's context must be current.
  bool start(const LiveRecordingSettings& settings, render::GlProcLoader loader,
             std::string& error);
  bool active() const { return active_; }
  /// Call after every sample, in time order, with the snapshot of that sample (only
  /// read when the sample becomes a frame: `fill` is called then), the window's camera
  /// and overlays. False once writing failed; error() says why.
  template <class Fill>
  bool addSample(double t, Fill&& fill, const render::CameraSettings& camera,
                 const render::DrawOptions& options, const render::SceneHistory& history) {
    if (!active_) return true;
    if (!emit(clock_.advance(t))) return false;
    if (!clock_.wants(t)) return true;
    fill(snapshot_);
    return draw(camera, options, history);
  }
  /// Writes the last frames and moves the outputs into place.
  bool finish(std::string& error);
  void abort();
  /// Frees its GL objects; call with the window's context current, before it goes.
  void release();

  const std::string& error() const { return error_; }
  std::int64_t frames() const { return frames_; }
  const LiveRecordingSettings& settings() const { return settings_; }
  /// Where the recording goes, for messages.
  std::string describe() const;

 private:
  bool emit(int copies);
  bool draw(const render::CameraSettings& camera, const render::DrawOptions& options,
            const render::SceneHistory& history);

  LiveRecordingSettings settings_;
  bool active_ = false;
  render::SceneDrawer drawer_;
  bool drawerReady_ = false;
  SceneSurface surface_;
  render::FrameClock clock_;
  render::FrameWriter frameWriter_;
  render::VideoWriter video_;
  engine::WorldSnapshot snapshot_;
  std::shared_ptr<render::Image> held_;
  render::CameraSettings lastCamera_;
  bool cameraSet_ = false;
  std::string error_;
  std::int64_t frames_ = 0;
};

}  // namespace formsim::play
