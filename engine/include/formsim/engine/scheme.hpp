#pragma once
// A scheme: the distributed algorithm every robot runs once per controller sample, from
// what that robot can know, to a velocity command and the messages it sends on each graph.
// The paper's extended consensus and formation controller is the default scheme,
// `sorensen_ren` (docs/schemes.md); a scheme of one's own is a class derived from Scheme,
// registered by name (scheme_registry.hpp) and chosen with `[control] scheme = "NAME"`.
//
// What the engine keeps for a scheme, so that runs stay deterministic for any thread
// count and a simulation can be replayed exactly: a fixed number of doubles of state per
// robot (stateSize()), and per graph a fixed number of doubles per message. step() is
// called for many robots at once on several threads: it must read only its arguments and
// write only `state` and `out`. Faults act on what the scheme sees and sends, as for the
// paper's scheme: links drop, delay or lose its messages, sensor faults bias the pose,
// actuator faults act on the wheels, roles decide who reads the reference, and a
// byzantine leader's messages carry a wrong value in the fields layout().estimateField
// names.
//
// Interface version 1 (kSchemeInterfaceVersion): changed only on purpose, and said so in
// docs/schemes.md.

#include <formsim/engine/formation_state.hpp>
#include <formsim/engine/simulation_def.hpp>
#include <formsim/engine/trajectory.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace formsim::engine {

inline constexpr int kSchemeInterfaceVersion = 1;
/// The most doubles a message on one graph, and a robot's state, may hold.
inline constexpr int kMaxSchemeMessage = 64;
inline constexpr int kMaxSchemeState = 4096;

/// The two graphs a scheme may send on.
enum class SchemeGraph { kEstimation = 0, kControl = 1 };

/// The shape of a scheme's messages, fixed for a run.
struct MessageLayout {
  int estimationSize = 0;  ///< doubles per message on the estimation graph (0: sends none)
  int controlSize = 0;     ///< doubles per message on the control graph
  /// Where a message holds the sender's estimate of the virtual frame (x, y, theta at
  /// [f, f+2] of its message on estimateGraph); -1 when none does. byzantine_leader
  /// falsifies those fields.
  int estimateField = -1;
  SchemeGraph estimateGraph = SchemeGraph::kEstimation;
  int size(SchemeGraph g) const { return g == SchemeGraph::kEstimation ? estimationSize : controlSize; }
};

/// A message on one of the robot's in-edges, as the robot has it at this sample.
struct ReceivedMessage {
  int sender = -1;            ///< the sender's robot index
  int senderId = 0;           ///< its id, as the scenario names it
  bool senderIsLeader = false;  ///< the robot knows its neighbour's role, as in the paper
  double weight = 1.0;        ///< the edge's weight (k_ij on the control graph)
  std::int64_t sentAt = -1;   ///< the sample it was sent after; -1: the initial message
  bool fresh = false;         ///< delivered at this sample; false: the last one, held
  std::span<const double> payload;  ///< layout().size(graph) doubles
};

/// Everything robot i may know at one sample.
struct RobotView {
  int robot = 0;                 ///< index
  int id = 0;
  double t = 0.0;                ///< s, the sample's time on the robot's clock
  Role role = Role::kSimple;
  Eigen::Vector3d pose{0.0, 0.0, 0.0};  ///< axle centre x, y, heading as [control] pose gives it
  Vec2 handPoint{0.0, 0.0};      ///< m, the hand point of that pose, d ahead of the axle
  std::array<double, 2> wheelSpeed{0.0, 0.0};  ///< m/s at the tyre, left and right (encoders)
  /// xi_d and xidot_d: for a leader, and for every robot when the scheme reads the
  /// reference everywhere (Scheme::readsReferenceEverywhere); nothing otherwise.
  std::optional<ReferenceSample> reference;
  const RobotDef* def = nullptr;  ///< the robot's own settings: offset r_iF, alpha_i, type
  const SimulationDef* sim = nullptr;  ///< the run's settings: period T, gamma, the graphs
  std::span<const ReceivedMessage> estimation;  ///< in-edges of the estimation graph
  std::span<const ReceivedMessage> control;     ///< in-edges of the control graph
};

/// How a command is given.
enum class CommandMode {
  kHandPoint,  ///< (x, y): the hand point's velocity u_i in m/s, linearised as the paper does
  kUnicycle,   ///< (v, omega): forward speed m/s of the axle centre and turn rate rad/s
};

/// What robot i's step returns. The engine sizes the messages before the call.
struct RobotOutput {
  CommandMode mode = CommandMode::kHandPoint;
  Vec2 command{0.0, 0.0};
  /// The virtual frame the robot steers by, xi_i, and its rate: the records' est_*
  /// columns, the estimation errors and the frames show them.
  FormationState estimate = FormationState::Zero();
  FormationState estimateRate = FormationState::Zero();
  Vec2 desiredPoint{0.0, 0.0};  ///< m, r_i^d: the slot the robot steers its hand point to
  bool isolated = false;        ///< the robot heard no neighbour it needs (an event says so)
  std::span<double> estimationMessage;  ///< to fill: what it sends on the estimation graph
  std::span<double> controlMessage;     ///< and on the control graph
  /// To fill: this sample's values of the scheme's own columns (Scheme::columns()).
  std::span<double> columns;
};

/// What a scheme knows of the run when it starts robot i.
struct RobotStart {
  int robot = 0;
  const RobotDef* def = nullptr;
  const SimulationDef* sim = nullptr;  ///< the whole definition (gains, graphs, period)
};

class Scheme {
 public:
  virtual ~Scheme() = default;
  /// The name it is registered under.
  virtual std::string name() const = 0;
  virtual MessageLayout layout() const = 0;
  /// Doubles of state the engine keeps per robot for the scheme (0: none).
  virtual int stateSize() const { return 0; }
  /// Whether every robot reads the reference, not only the leaders.
  virtual bool readsReferenceEverywhere() const { return false; }
  /// Names of per-robot values of its own the scheme records each sample, after the
  /// fixed columns of timeseries.csv and in Simulation.state() (lower case, digits and
  /// `_`, none a fixed column's name).
  virtual std::vector<std::string> columns() const { return {}; }
  /// Robot i's initial state, its first estimate and the messages its neighbours hold
  /// before sample 0. The defaults: zero state, the robot's initial estimate, zero messages.
  virtual void start(const RobotStart& robot, std::span<double> state, FormationState& estimate,
                     std::span<double> estimationMessage, std::span<double> controlMessage) const;
  /// One sample of robot i.
  virtual void step(const RobotView& view, std::span<double> state, RobotOutput& out) const = 0;
};

}  // namespace formsim::engine
