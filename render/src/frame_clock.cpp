#include <formsim/render/frame_clock.hpp>

#include <cmath>

namespace formsim::render {
namespace {

// Frame times and sample times are both sums of rounded decimals (k * 0.05 vs k / 30):
// a sample within a millionth of a frame of a frame time counts as on it.
constexpr double kTolerance = 1e-6;

}  // namespace

std::int64_t FrameClock::framesBefore(double t) const {
  return static_cast<std::int64_t>(std::ceil(t * fps_ - kTolerance));
}

int FrameClock::advance(double t) {
  previousSample_ = lastSample_;
  lastSample_ = t;
  ++samples_;
  const std::int64_t due = framesBefore(t);
  if (due <= next_) {
    return 0;
  }
  const int count = holding_ ? static_cast<int>(due - next_) : 0;
  next_ = due;
  emitted_ += count;
  return count;
}

bool FrameClock::wants(double t) const {
  // advance(t) left next_ at the first frame at or after t; the sample shows it if it
  // comes before the next sample, whose time is predicted from the last spacing.
  const double nextFrame = static_cast<double>(next_);
  if (samples_ < 2) {
    return true;
  }
  const double spacing = lastSample_ - previousSample_;
  if (!(spacing > 0.0)) {
    return true;
  }
  return nextFrame < (t + spacing) * fps_ - kTolerance;
}

int FrameClock::finish(double end) {
  if (!holding_) {
    return 0;
  }
  holding_ = false;
  const double spacing = samples_ >= 2 ? lastSample_ - previousSample_ : 0.0;
  const bool toEnd =
      end > lastSample_ && end - lastSample_ <= spacing * (1.0 + 1e-6) + kTolerance / fps_;
  // Frames before `end`, or up to and including the last sample's time.
  const std::int64_t stop =
      toEnd ? framesBefore(end)
            : static_cast<std::int64_t>(std::floor(lastSample_ * fps_ + kTolerance)) + 1;
  if (stop <= next_) {
    return 0;
  }
  const int count = static_cast<int>(stop - next_);
  next_ = stop;
  emitted_ += count;
  return count;
}

}  // namespace formsim::render
