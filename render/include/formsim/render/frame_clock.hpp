#pragma once
// Which simulation samples become video frames. Frames are spaced 1/fps apart in
// SIMULATED time: frame k shows the latest sample at or before t_k = k / fps.
//
// How many frames a run gives:
// - a run whose end time is known (finish(end), with the last sample less than one
//   sample spacing before it, as the engine's records are: the last is at duration - T)
//   gives ceil(end * fps) frames, k / fps < end: a 60 s run at 30 fps is 1800 frames, a
//   video exactly 60 s long;
// - otherwise (no end given, or a run stopped early) the frames run up to and including
//   the last sample: floor(t_last * fps) + 1, both t = 0 and the last instant shown.
//
// The clock only sees samples as they come, so a rendered sample is "held" until the
// next one shows how many frame times it covers; that is when its frames are emitted.
// When samples come faster than frames, only those that will be shown are rendered
// (the next sample time is predicted from the spacing of the last two, which is exact
// for formsim's fixed controller period). Frame times before the first sample are
// skipped: nothing is known about them.

#include <cstdint>

namespace formsim::render {

class FrameClock {
 public:
  explicit FrameClock(double fps = 30.0) : fps_(fps > 0.0 ? fps : 30.0) {}

  /// Call with every sample time, increasing. Returns how many frames the held sample
  /// covers now that a later sample exists (0 when none is held or none is due).
  int advance(double t);
  /// After advance(t): whether the sample at t must be rendered (and then held). True
  /// for the first two samples, whose successors' spacing is not known yet.
  bool wants(double t) const;
  /// Records that the sample last given to advance() was rendered and is now held.
  void hold() { holding_ = true; }
  /// At the end of the run: how many frames the held sample still covers: up to `end`
  /// (exclusive) when the last sample is within one spacing of it, else up to and
  /// including the last sample's time.
  int finish(double end = -1.0);

  double fps() const { return fps_; }
  /// Frames emitted so far (advance and finish results summed).
  std::int64_t frames() const { return emitted_; }
  /// Simulated time of frame k, s.
  double frameTime(std::int64_t k) const { return static_cast<double>(k) / fps_; }

 private:
  /// Frames with index < this are due when a sample at t exists (frame times strictly
  /// before t, with a rounding margin).
  std::int64_t framesBefore(double t) const;

  double fps_;
  std::int64_t next_ = 0;  // first frame index not emitted yet
  std::int64_t emitted_ = 0;
  bool holding_ = false;
  double lastSample_ = 0.0, previousSample_ = 0.0;
  int samples_ = 0;
};

}  // namespace formsim::render
