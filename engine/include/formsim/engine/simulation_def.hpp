#pragma once
// The compiled model of a run: everything that stays fixed while it runs. The scenario
// loader fills it from TOML; the engine never reads files.

#include <formsim/engine/execution_def.hpp>
#include <formsim/engine/formation_state.hpp>
#include <formsim/engine/graph.hpp>
#include <formsim/engine/robot_type.hpp>
#include <formsim/engine/safety_def.hpp>
#include <formsim/engine/trajectory.hpp>
#include <formsim/engine/world_def.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace formsim::engine {

/// A robot's part in the estimator (docs/spec.md, section 2).
enum class Role {
  kLeader,       ///< knows xi_d and anchors the consensus to it
  kIntelligent,  ///< a follower that listens only to leaders when it hears one
  kSimple,       ///< a follower that listens to every in-neighbour
};

/// The role as scenario files, outputs and windows spell it: "leader", "intelligent" or
/// "simple".
const char* roleName(Role role);

/// What a follower with no usable in-neighbour does with its estimate.
enum class IsolatedPolicy {
  kDeadReckon,  ///< keep integrating its last rate
  kHold,        ///< stop: rate zero
};

/// Where the controller's hand point comes from.
enum class PoseSource {
  kOdometry,  ///< dead reckoning from the wheel encoders, as on the paper's robots
  kTruth,     ///< the true pose from the physics
};

struct RobotDef {
  int id = 0;                   ///< the scenario's name for the robot (any integer, unique)
  RobotTypeDef type;
  Eigen::Vector3d startPose{0.0, 0.0, 0.0};  ///< axle centre x m, y m, heading rad
  Role role = Role::kSimple;
  Vec2 offset{0.0, 0.0};        ///< m, r_iF: the robot's slot in the virtual frame
  FormationState initialEstimate = FormationState::Zero();  ///< xi_i[0]
  double alpha = 1.0;           ///< 1/s, alpha_i: gain on the robot's own tracking error
  bool active = true;           ///< false: the robot is absent until a fault makes it join
};

/// A sample that no run reaches: past any time within limits::kTime, and small enough that
/// a start plus a length in samples cannot overflow an int64.
inline constexpr std::int64_t kNeverSample = std::int64_t{1} << 61;
/// `seconds` in samples of `period`, rounded and saturated: 0 for any time before the start
/// (NaN too), kNeverSample for any time too far off to count.
std::int64_t samplesIn(double seconds, double period);

class Scheme;

struct SimulationDef {
  double duration = 60.0;          ///< s
  double physicsStep = 0.01;       ///< s, h
  int stepsPerSample = 5;          ///< controller period T = stepsPerSample * h
  std::uint64_t seed = 1;
  double settleTime = 10.0;        ///< s, start of the settled window of the summaries
  WorldDef world;
  std::vector<RobotDef> robots;    ///< index in this list = robot index in the graphs
  TrajectoryDef trajectory;
  double gamma = 2.0;              ///< 1/s, estimator consensus gain
  IsolatedPolicy isolated = IsolatedPolicy::kDeadReckon;
  Digraph estimationGraph;         ///< G_vc
  Digraph controlGraph;            ///< G, weights k_ij
  PoseSource pose = PoseSource::kOdometry;
  SafetyDef safety;                ///< the optional layer between controller and vehicle
  int maxFormationPairs = 20000;   ///< above this many robot pairs the formation error
                                   ///< is the mean over a fixed, seeded sample of pairs
  int messageHistory = 1;          ///< samples of sent messages kept for delayed delivery
  ExecutionDef execution;          ///< how each robot runs in real time (spec section 7)
  int threads = 1;                 ///< threads for the per-robot work of a step; Box2D's
                                   ///< step stays on one. Results are the same for any count
  /// The scheme every robot runs (scheme.hpp), by name; null `scheme` is the default,
  /// the paper's, which the engine runs by its own code.
  std::string schemeName = "sorensen_ren";
  std::shared_ptr<const Scheme> scheme;

  double controllerPeriod() const { return physicsStep * stepsPerSample; }
  std::int64_t totalSamples() const;
  /// The sample nearest `seconds` (samplesIn at this period).
  std::int64_t sampleAt(double seconds) const;
};

/// Problems that make a definition unusable, one sentence each; empty when it is valid.
/// The scenario loader reports its own, located errors first; this is the engine's last word.
std::vector<std::string> validate(const SimulationDef& def);

}  // namespace formsim::engine
