#pragma once
// The path from a wheel-speed command to the set point the wheel servo follows (docs/
// spec.md, section 7.4): a command takes effect `commandLatency` after it was issued (the
// serial link and the motor controller's own cycle), and the set point then moves toward
// it by at most maxAcceleration * h per physics step (the motor controller's acceleration
// profile). With neither, the set point is the command, at once.

#include "flight_queue.hpp"

#include <formsim/engine/execution_def.hpp>

#include <array>
#include <vector>

namespace formsim::engine {

class MotorModel {
 public:
  using WheelPair = std::array<double, 2>;  ///< m/s at the tyre, left and right

  MotorModel() = default;
  explicit MotorModel(const MotorDef& def) : def_(def) {}

  /// The controller issues `setPoint` at true time t (s).
  void command(double t, const WheelPair& setPoint);
  /// The set point during the physics step that starts at true time t and lasts h: the
  /// newest command whose latency has passed by t, approached at the acceleration limit.
  WheelPair setPointAt(double t, double h);

 private:
  struct Command {
    double effective = 0.0;  // s, issue time + latency
    WheelPair setPoint{0.0, 0.0};
  };
  MotorDef def_;
  FlightQueue<Command, 2> pending_;  // in issue order
  WheelPair target_{0.0, 0.0};
  WheelPair applied_{0.0, 0.0};
};

}  // namespace formsim::engine
