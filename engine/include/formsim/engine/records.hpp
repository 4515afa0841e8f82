#pragma once
// What the simulation reports after each controller sample: per-robot and team values,
// and events. Plain data, read by the output writers and the renderer.

#include <formsim/engine/contacts.hpp>
#include <formsim/engine/formation_state.hpp>
#include <formsim/engine/metrics.hpp>
#include <formsim/engine/simulation_def.hpp>
#include <formsim/engine/trajectory.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace formsim::engine {

struct RobotRecord {
  int id = 0;
  Role role = Role::kSimple;
  bool alive = true;     ///< in the team: present and not lost
  bool isolated = false; ///< a follower with no usable estimation neighbour this sample
  Eigen::Vector3d pose{0.0, 0.0, 0.0};      ///< true axle centre x, y (m) and heading (rad)
  Vec2 handPoint{0.0, 0.0};                 ///< m, true hand point r_i
  Eigen::Vector3d odometryPose{0.0, 0.0, 0.0};  ///< the pose the controller believes
  Vec2 odometryHandPoint{0.0, 0.0};         ///< m, the hand point the controller uses
  FormationState estimate = FormationState::Zero();  ///< xi_i
  FormationState estimateRate = FormationState::Zero();  ///< xidot_i
  Vec2 desiredPoint{0.0, 0.0};              ///< m, r_i^d from the robot's own estimate
  Vec2 trueDesiredPoint{0.0, 0.0};          ///< m, the slot computed from the true xi_d
  Vec2 command{0.0, 0.0};                   ///< m/s, u_i as sent to the vehicle (after the safety layer)
  double estimationError = 0.0;             ///< m
  double estimationErrorRad = 0.0;          ///< rad, signed wrap(theta_d - theta_i)
  double trackingError = 0.0;               ///< m
  std::array<double, 2> wheelSpeed{0.0, 0.0};  ///< m/s at the tyre, left and right
  std::array<double, 2> wheelSlip{0.0, 0.0};   ///< m/s, tyre speed minus ground speed
  // Collisions and the safety layer (contacts.hpp).
  bool present = true;           ///< in the world (a lost robot is, as an obstacle)
  int contactsStarted = 0;       ///< contacts that started in the controller period before t
  double contactTime = 0.0;      ///< s in contact in that period
  /// m, to the nearest other chassis at t; NaN when absent or alone
  double nearestChassis = std::numeric_limits<double>::quiet_NaN();
  double safetyCorrection = 0.0; ///< m/s, how much the safety layer changed u_i
};

struct SampleRecord {
  std::int64_t sample = 0;
  double t = 0.0;  ///< s
  ReferenceSample reference;
  TeamSample team;
  std::vector<RobotRecord> robots;  ///< in SimulationDef::robots order
  bool safetyLayer = false;         ///< [control.safety] is on: its column is recorded
  /// A scheme's own columns (Scheme::columns()) and their values this sample, robot by
  /// robot: schemeValues[robot * schemeColumns.size() + c]. Empty for the paper's scheme.
  std::vector<std::string> schemeColumns;
  std::vector<double> schemeValues;
};

enum class EventKind {
  kTopology,   ///< the effective graphs changed; carries the spanning-tree verdict
  kIsolated,   ///< robots became isolated (no usable estimation neighbour)
  kReconnected,///< robots stopped being isolated
  kNonFinite,  ///< a value of the state stopped being a finite number: the run stops
  kContact,    ///< two bodies started to touch during a physics step
};

struct SimEvent {
  std::int64_t sample = 0;
  double t = 0.0;
  EventKind kind = EventKind::kTopology;
  bool spanningTree = true;        ///< kTopology: the verdict on the estimation graph
  std::vector<int> robotIds;       ///< kTopology: cut-off robots; otherwise: the robots concerned
  std::vector<int> leaderIds;      ///< kTopology: the leaders now
  int estimationEdges = 0;         ///< kTopology: usable edges now
  int controlEdges = 0;
  /// kTopology: spectral radius of the sampled estimator on the usable graph (below 1:
  /// it converges); negative when the team is too large to check.
  double estimatorSpectralRadius = -1.0;
  /// kNonFinite: what is not finite ("estimate", "pose", ...); robotIds holds the robot,
  /// or nothing when it is the reference itself.
  std::string quantity;
  /// kContact: robotIds holds the robot (two for robot-robot, lower index first); what
  /// it touched, the obstacle's or wall's index in its list, and the normal impulse
  /// (N s, summed over the contact points) of the step in which they met.
  ContactWith contactWith = ContactWith::kRobot;
  int contactIndex = -1;
  double normalImpulse = 0.0;
};

/// Why a simulation stopped before its duration: a value of the state that is no longer
/// a finite number (a gain or speed so large that the scheme overflowed).
struct SimulationFailure {
  std::int64_t sample = 0;
  double t = 0.0;        ///< s
  int robotId = -1;      ///< -1: the reference, not a robot
  std::string quantity;  ///< as in SimEvent::quantity
  /// "robot 3: the estimate is not a finite number at sample 12 (t = 0.6 s)"
  std::string message() const;
};

/// The first quantity of one robot's record that is not finite ("pose", "estimate xi"...),
/// or null when all are.
const char* nonFiniteQuantity(const RobotRecord& robot);

/// The first value of `record` that is not finite, among the robots with `checked[i]`
/// (those present in the world) and the reference; nothing when all are finite.
std::optional<SimulationFailure> firstNonFinite(const SampleRecord& record, const std::vector<char>& checked);

}  // namespace formsim::engine
