#include "motor_model.hpp"

#include <algorithm>

namespace formsim::engine {

namespace {
// A command whose effective time is within this of a step's start takes effect in that
// step: times are sums of steps and latencies, equal only up to rounding.
constexpr double kTimeTolerance = 1e-9;
}  // namespace

void MotorModel::command(double t, const WheelPair& setPoint) {
  pending_.push_back({t + def_.commandLatency, setPoint});
}

MotorModel::WheelPair MotorModel::setPointAt(double t, double h) {
  // Commands are issued in time order, so the ones due form a prefix; the newest of them wins.
  if (pending_.empty() && applied_ == target_) return applied_;  // settled: nothing to do
  std::size_t due = 0;
  const Command* queued = pending_.begin();
  while (due < pending_.size() && queued[due].effective <= t + kTimeTolerance) ++due;
  if (due > 0) {
    target_ = queued[due - 1].setPoint;
    pending_.eraseFront(due);
  }
  if (def_.maxAcceleration <= 0.0) {
    applied_ = target_;
    return applied_;
  }
  const double step = def_.maxAcceleration * h;
  for (int w = 0; w < 2; ++w) applied_[w] += std::clamp(target_[w] - applied_[w], -step, step);
  return applied_;
}

}  // namespace formsim::engine
