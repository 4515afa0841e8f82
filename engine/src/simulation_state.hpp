#pragma once
// The mutable state of a Simulation and its phases, shared by the files that implement
// them: simulation.cpp (construction, the lock-step sample and its phases),
// simulation_views.cpp (topology, effective graphs, snapshots) and robot_clock_step.cpp
// (the same phases, each robot on its own clock: docs/spec.md, section 7),
// simulation_record.cpp (the sample's record, each robot's and the team's),
// simulation_actuation.cpp (motor commands, the drive trains of each physics step) and
// simulation_collisions.cpp (contacts, the chassis' distances, the safety layer).

#include "chassis_proximity.hpp"
#include "communication.hpp"
#include "contact_log.hpp"
#include "controller.hpp"
#include "drive_train.hpp"
#include "estimator.hpp"
#include "message_channel.hpp"
#include "motor_model.hpp"
#include "odometry.hpp"
#include "physics_world.hpp"
#include "robot_clock.hpp"
#include "robot_parallel.hpp"
#include "safety_filter.hpp"

#include <formsim/engine/scheme.hpp>

#include <formsim/engine/metrics.hpp>
#include <formsim/engine/random.hpp>
#include <formsim/engine/simulation.hpp>

#include <array>
#include <optional>
#include <utility>
#include <vector>

class b2Body;

namespace formsim::engine {

// Per robot, everything that changes while the simulation runs.
struct RobotRuntime {
  // First what every physics step reads and writes (simulation_actuation.cpp), side by
  // side: in a team too large for the cache, each robot's step then misses on two lines
  // of it, not five. (The body's pointer is in State::bodies: the stepping thread reads
  // those every step, and a line it reads must not be one another thread writes.)
  const DriveTrainParams* drive = nullptr;  // one of State::driveParams
  std::array<WheelState, 2> wheels;
  WheelDrive wheelDrive;
  std::array<double, 2> slip{0.0, 0.0};
  MotorModel motor;  // read every physics step when motors are modelled (robot clocks)
  Odometry odometry;
  Eigen::Vector3d sensedPose{0.0, 0.0, 0.0};  // what the controller believes
  Vec2 sensedAxis{1.0, 0.0};                   // headingAxis(sensedPose.z()), for control and record
  Eigen::Vector3d accumulatedDrift{0.0, 0.0, 0.0};
  FormationState xi = FormationState::Zero();     // xi_i[k]
  FormationState xidot = FormationState::Zero();  // xidot_i[k], once estimated
  Vec2 error{0.0, 0.0};                           // e_i[k]
  Role role = Role::kSimple;
  bool becameLeader = false;
  Random noise;
  std::array<MetricAccumulator, 3> metrics;  // estimation m, estimation rad, tracking
  // The execution model (section 7): the robot's clock, what it read at its last sample,
  // and how many samples it has taken (its messages' sequence number).
  RobotClock clock;
  double lastClock = 0.0;
  std::int64_t samplesTaken = 0;
};

// A robot's chassis as a physics step left it, copied out of Box2D (in its own floats, so
// every value read from it has the bits the body holds) by the thread that steps the
// physics. The robot phases on other threads read this copy and never the body: a body's
// memory then stays with the one core that steps it, instead of crossing between cores.
struct ChassisState {
  float x = 0.0f, y = 0.0f;          // the body's origin, m
  float cosAngle = 1.0f, sinAngle = 0.0f;
  float angle = 0.0f;                // rad, unwrapped as Box2D keeps it
  float vx = 0.0f, vy = 0.0f;        // m/s
  float angularVelocity = 0.0f;      // rad/s
};

// A drive train's impulses on its chassis, as Box2D takes them, for the stepping thread
// to apply.
struct ChassisImpulse {
  float x = 0.0f, y = 0.0f, angular = 0.0f;
  bool any = false;
};

// What the team's part of the record reads of each robot's, side by side, written by the
// robot's own pass: the team's maxima, the finiteness check and the pairs' formation
// error then read this short row instead of the robot's whole record, which stays with
// the thread that wrote it.
struct RecordRow {
  Vec2 handPoint{0.0, 0.0};
  double estimationError = 0.0, estimationErrorRad = 0.0, trackingError = 0.0;
  bool alive = false;
  bool finite = true;  // every recorded value of a robot in the world is finite
};

// What a scheme's step decided for its robot (scheme.hpp), kept apart from RobotRuntime so
// that the built-in scheme's state keeps its layout.
struct SchemeDecision {
  CommandMode mode = CommandMode::kHandPoint;
  Vec2 command{0.0, 0.0};
  Vec2 desiredPoint{0.0, 0.0};
};

struct FormationPair {
  int a = 0;
  int b = 0;
  double desiredDistance = 0.0;  // m, ||r_aF - r_bF||
};

Eigen::Vector3d axlePoseOf(const b2Body* body, double axleOffset);
Eigen::Vector3d axlePoseOf(const ChassisState& chassis, double axleOffset);
ChassisState chassisOf(const b2Body& body);
std::vector<int> robotIdsOf(const std::vector<RobotDef>& robots);

struct Simulation::State {
  SimulationDef def;
  ReferenceTrajectory trajectory;
  PhysicsWorld physics;
  CommunicationLayer communication;
  Seams seams;
  std::vector<RobotRuntime> robots;
  std::vector<b2Body*> bodies;  // robot i's chassis in Box2D
  std::vector<DriveTrainParams> driveParams;  // robots of one type share theirs
  std::vector<char> inWorld;  // each robot's seams' `present`, taken once per sample for its physics steps
  std::vector<ChassisState> chassis;     // each robot's body as of physics step chassisStep
  std::int64_t chassisStep = -1;
  std::vector<ChassisImpulse> impulses;  // scratch: each drive train's impulses of this step
  std::vector<FormationPair> pairs;
  std::optional<ReferenceSample> referenceOverride;
  ReferenceSample reference;
  std::int64_t sample = 0;
  std::int64_t step = 0;
  SampleRecord record;
  std::vector<RecordRow> recordRows;  // one per robot, as the record's robots
  std::vector<SimEvent> events;
  std::array<MetricAccumulator, 4> teamMetrics;
  LeaderReachability reachability;
  // Each follower's estimator found no neighbour (eq. 3 cannot run), written by its own
  // estimator; here and not in RobotRuntime, since reportIsolation reads every robot's.
  std::vector<char> isolatedNow;
  // Per robot, whether it is a leader (robots[i].role == kLeader), for its neighbours'
  // estimators: a byte a neighbour, not a line of the neighbour's runtime state each.
  std::vector<char> leaders;
  std::vector<char> reportedIsolated;  // isolation as last reported in an event
  std::vector<char> checkedRobots;     // robots whose record must be finite this sample (scratch)
  std::optional<SimulationFailure> failure;
  const std::atomic<bool>* stop = nullptr;  // Simulation::setStopFlag
  bool cutShort = false;
  // Whether a stop was asked for; then the sample in progress ends at this physics step.
  bool stopAsked() {
    if (stop && stop->load(std::memory_order_relaxed)) cutShort = true;
    return cutShort;
  }
  // The execution model (section 7): robots sample on their own clocks and messages
  // travel in continuous time; motors with latency or an acceleration limit.
  bool onRobotClocks = false;
  bool motorsModelled = false;
  MessageChannels channels;
  // Every robot's next sample start, side by side so that a physics step finds the
  // samples due in it with one short scan; and those, as (start, robot) in order.
  std::vector<double> nextStarts;
  std::vector<std::pair<double, int>> dueSamples;
  // Collisions and the optional safety layer (simulation_collisions.cpp).
  ContactLog contacts;
  ChassisProximity proximity;
  std::optional<SafetyFilter> safety;
  std::vector<SensedBody> sensed;  // scratch: what the safety layer senses

  // The per-robot loops of the phases, on def.threads threads.
  RobotParallel parallel;

  explicit State(SimulationDef d)
      : def(std::move(d)),
        trajectory(def.trajectory),
        physics(def.world),
        contacts(robotIdsOf(def.robots), def.world),
        proximity(def.robots),
        parallel(def.threads) {}

  double period() const { return def.controllerPeriod(); }
  bool inTeam(int i) const {
    const RobotSeam& s = seams.robots[i];
    return s.present && s.computes && s.motion == Motion::kDriving;
  }
  ReferenceSample referenceAt(double t) const { return referenceOverride ? *referenceOverride : trajectory.at(t); }

  void refreshTopology();
  void communicate() {
    parallel.forEach(robots.size(), [this](std::size_t i) { communication.deliverTo(static_cast<int>(i), sample, seams); });
  }
  void sense();
  /// Reads robot i's encoders `sinceStep` s after the current physics step began.
  void senseRobot(std::size_t i, double sinceStep);
  void estimate();
  void estimateRobot(std::size_t i, const ReferenceSample& robotReference);
  void control();
  void controlRobot(std::size_t i);
  void issueMotorCommands();
  void takePresence();
  void prefetchBatch(std::size_t batch, bool viaCopies) const;  // of actuate's batches
  void prefetchBody(std::size_t i) const;
  void reportIsolation();
  /// xi_i as robot i believes it at the record time: its last estimate, carried on at its
  /// rate over its own clock's time since (robot clocks only).
  FormationState estimateAtRecord(std::size_t i) const;
  // The sample's record (simulation_record.cpp): each robot's, then the team's.
  struct RecordFrame {
    Eigen::Matrix2d referenceRotation;  // R(theta_d) at t
    bool settled = false;               // t is past the settle time: metrics count it
  };
  /// One lock-step sample's robot phases without the safety layer: sense, estimate,
  /// control, record and fill the outbox, robot by robot (simulation.cpp).
  RecordFrame sampleRobotByRobot();
  void recordSample();  // recordRobots, recordTeam, recordTeamFromRecord
  RecordFrame recordRobots();
  RecordFrame beginRecord();
  void recordRobot(std::size_t i, const RecordFrame& frame);
  void recordTeam();  // maxima and contacts
  /// The formation error, the chassis' distances and the metrics: from the record and the
  /// chassis placed by recordRobot alone, so it may run while the physics steps.
  void recordTeamFromRecord(const RecordFrame& frame);
  bool stopIfNotFinite();
  void broadcast();
  /// xi_i[k+1] = xi_i[k] + T xidot_i[k], and robot i's message of it.
  void fillOutbox(std::size_t i);
  void actuate();
  /// One batch of robots' drive trains; their bodies read and pushed directly, or through
  /// `chassis` and `impulses`.
  void actuateBatch(std::size_t batch, bool viaCopies);
  static void apply(b2Body& body, const ChassisImpulse& impulse);
  /// Hands each drive train's impulses of this step to its body.
  void applyImpulses();
  /// One Box2D step, then the contact events of that step.
  void stepPhysics();
  /// Copies every body's pose and velocity into `chassis`.
  void readChassis();
  /// Every robot's true hand point and velocity, as the safety layer senses them now.
  void senseForSafety();
  /// Robot i's command u_i after the safety layer.
  Vec2 filterCommand(std::size_t i, const Vec2& nominal);

  // scheme_step.cpp: a scheme of its own (def.scheme). Null for the paper's scheme.
  const Scheme* scheme = nullptr;
  MessageLayout layout;
  int schemeStateSize = 0;
  std::vector<double> schemeState;      // [robot * schemeStateSize]
  std::vector<double> pendingMessages;  // [robot * (estimation + control size)]: its last step's
  std::vector<SchemeDecision> decisions;
  /// Each robot's initial state, estimate and first messages.
  void startScheme();
  /// Robot i's scheme step: its estimate, its command and the messages it sends.
  void stepScheme(std::size_t i, const ReferenceSample& reference);
  /// Robot i's wheels from its scheme's command (through the safety layer when it is on).
  void driveScheme(std::size_t i);
  /// What robot i's last step sent, stamped for this sample, falsified where a byzantine
  /// fault says so.
  void sendScheme(std::size_t i);

  // robot_clock_step.cpp
  void startRobotClocks();
  bool advanceOnRobotClocks();
  /// Starts loading what robot i's sample will touch (the next one due, in time order).
  void prefetchSample(std::size_t i) const;
  void runRobotSample(std::size_t i, double stepStart);
};

}  // namespace formsim::engine
