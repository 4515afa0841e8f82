#pragma once
// The seams of the robot stack where the world, and faults, act: the communication
// links, the robot's life, its actuators and its sensors, and the leader set. Fault
// models write these; the estimator and the controller only ever see their effects.

#include <formsim/engine/formation_state.hpp>

#include <array>
#include <vector>

namespace formsim::engine {

/// How a robot is taken out of the team.
enum class Motion {
  kDriving,  ///< the controller drives the wheels
  kHalted,   ///< motors braked: the robot stops and stays as an obstacle
  kFrozen,   ///< the wheels keep their last set points
};

struct RobotSeam {
  bool present = true;        ///< false: not in the world (not yet joined)
  bool sends = true;          ///< false: none of its messages are delivered
  bool computes = true;       ///< false: the estimator and controller do not run
  Motion motion = Motion::kDriving;
  std::array<double, 2> wheelGain{1.0, 1.0};     ///< actuator effectiveness (left, right)
  std::array<bool, 2> wheelStuck{false, false};  ///< a locked wheel
  double topSpeedScale = 1.0;                    ///< fraction of the type's top speed
  Eigen::Vector3d odometryBias{0.0, 0.0, 0.0};   ///< m, m, rad added to the odometry pose
  Eigen::Vector3d odometryDrift{0.0, 0.0, 0.0};  ///< m/s, m/s, rad/s: bias growth
  Eigen::Vector3d odometryNoise{0.0, 0.0, 0.0};  ///< standard deviation, m, m, rad
  bool odometryStuck = false;                    ///< the odometry pose stops updating
  FormationState sentEstimateError = FormationState::Zero();  ///< added to xi in its messages
};

/// One directed link of one graph, in the order of Digraph::edges().
struct LinkSeam {
  bool up = true;          ///< structural: false while a dropout or partition holds
  bool lostNow = false;    ///< this sample's message is lost (per-message loss)
  int delaySamples = 0;    ///< whole samples the message arrives late
  bool reorder = false;    ///< a late message may replace a newer one
};

struct Seams {
  std::vector<RobotSeam> robots;
  std::vector<LinkSeam> estimationLinks;  ///< one per edge of SimulationDef::estimationGraph
  std::vector<LinkSeam> controlLinks;     ///< one per edge of SimulationDef::controlGraph
  /// Set by whoever changes a structural flag (up, present, sends, a role), so the engine
  /// recomputes the effective graphs and reports the spanning-tree verdict once.
  bool topologyChanged = true;
};

}  // namespace formsim::engine
