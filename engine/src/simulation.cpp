#include <formsim/engine/angle.hpp>
#include "controller.hpp"
#include "feedback_linearisation.hpp"
#include "simulation_state.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace formsim::engine {

Eigen::Vector3d axlePoseOf(const b2Body* body, double axleOffset) {
  const b2Transform& x = body->GetTransform();
  return {x.p.x + axleOffset * x.q.c, x.p.y + axleOffset * x.q.s, body->GetAngle()};
}

Eigen::Vector3d axlePoseOf(const ChassisState& chassis, double axleOffset) {
  return {chassis.x + axleOffset * chassis.cosAngle, chassis.y + axleOffset * chassis.sinAngle, chassis.angle};
}

namespace {

// Each wheel's diameter calibration error (section 7.3), drawn from the robot's own stream;
// none is drawn when the model has no error, so that no stream is read.
std::array<double, 2> calibrationErrors(const SimulationDef& def, int robot) {
  const DistributionDef& error = def.execution.encoders.wheelDiameterError;
  if (error.alwaysZero()) return {0.0, 0.0};
  Random random = Random::stream(def.seed, StreamPurpose::kEncoderCalibration, static_cast<std::uint64_t>(robot));
  const double left = draw(error, random);
  return {left, draw(error, random)};
}

int metricSlot(Metric metric) {
  switch (metric) {
    case Metric::kEstimationError: return 0;
    case Metric::kEstimationErrorRad: return 1;
    default: return 2;
  }
}

}  // namespace

Simulation::Simulation(SimulationDef def) : state_(std::make_unique<State>(std::move(def))) {
  State& s = *state_;
  assert(validate(s.def).empty());
  const int n = static_cast<int>(s.def.robots.size());
  s.seams.robots.assign(static_cast<std::size_t>(n), RobotSeam{});
  s.seams.estimationLinks.assign(s.def.estimationGraph.edgeCount(), LinkSeam{});
  s.seams.controlLinks.assign(s.def.controlGraph.edgeCount(), LinkSeam{});
  s.robots.resize(static_cast<std::size_t>(n));
  s.bodies.reserve(static_cast<std::size_t>(n));
  std::vector<RobotMessage> initial(static_cast<std::size_t>(n));
  std::vector<std::size_t> driveOf(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const RobotDef& def = s.def.robots[i];
    RobotRuntime& r = s.robots[i];
    s.bodies.push_back(s.physics.addRobot(def.type, def.startPose, i));
    const DriveTrainParams drive =
        makeDriveTrainParams(def.type, s.def.world.floorFriction, s.def.world.gravity, s.def.physicsStep);
    // A run of robots of one type (the usual team) shares one copy: it stays in the cache.
    if (s.driveParams.empty() || std::memcmp(&drive, &s.driveParams.back(), sizeof drive) != 0) {
      s.driveParams.push_back(drive);
    }
    driveOf[i] = s.driveParams.size() - 1;
    r.odometry = Odometry(def.startPose, def.type.wheelDiameter / 2, def.type.wheelBase, def.type.encoderTicksPerRev,
                          calibrationErrors(s.def, i));
    r.motor = MotorModel(s.def.execution.motors);
    r.sensedPose = def.startPose;
    r.sensedAxis = headingAxis(r.sensedPose.z());
    r.xi = wrapState(def.initialEstimate);
    r.role = def.role;
    r.noise = Random::stream(s.def.seed, StreamPurpose::kSensorNoise, static_cast<std::uint64_t>(i));
    s.seams.robots[i].present = def.active;
    initial[i].xi = r.xi;
  }
  for (int i = 0; i < n; ++i) s.robots[i].drive = &s.driveParams[driveOf[i]];  // now that it stays put
  s.inWorld.assign(static_cast<std::size_t>(n), 0);
  s.chassis.resize(static_cast<std::size_t>(n));
  s.impulses.resize(static_cast<std::size_t>(n));
  s.physics.world().SetContactListener(&s.contacts);
  if (s.def.safety.enabled) s.safety.emplace(s.def.safety, s.def.world, s.def.robots);
  s.record.safetyLayer = s.def.safety.enabled;
  s.communication = CommunicationLayer(s.def.estimationGraph, s.def.controlGraph, initial, s.def.messageHistory);
  if (s.def.scheme) s.startScheme();
  s.isolatedNow.assign(static_cast<std::size_t>(n), 0);
  s.leaders.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) s.leaders[static_cast<std::size_t>(i)] = s.robots[i].role == Role::kLeader;
  s.reportedIsolated.assign(static_cast<std::size_t>(n), 0);

  // The formation error is a mean over robot pairs; past maxFormationPairs it is the mean
  // over a fixed seeded sample of pairs, so that it stays O(pairs) per sample.
  const std::int64_t allPairs = static_cast<std::int64_t>(n) * (n - 1) / 2;
  auto addPair = [&s](int a, int b) {
    s.pairs.push_back({a, b, (s.def.robots[a].offset - s.def.robots[b].offset).norm()});
  };
  if (allPairs <= s.def.maxFormationPairs) {
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) addPair(a, b);
  } else {
    Random pick = Random::stream(s.def.seed, StreamPurpose::kFormationPairs, 0);
    while (static_cast<int>(s.pairs.size()) < s.def.maxFormationPairs) {
      const int a = static_cast<int>(pick.below(static_cast<std::uint64_t>(n)));
      const int b = static_cast<int>(pick.below(static_cast<std::uint64_t>(n)));
      if (a != b) addPair(std::min(a, b), std::max(a, b));
    }
  }
  s.record.robots.resize(static_cast<std::size_t>(n));
  s.recordRows.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) s.record.robots[i].id = s.def.robots[i].id;
  s.motorsModelled = !s.def.execution.motors.ideal();
  if (s.def.execution.onRobotClocks()) s.startRobotClocks();
}

Simulation::~Simulation() = default;

bool Simulation::advance(SampleHook* hook) {
  State& s = *state_;
  if (finished()) return false;
  // The order of one controller sample k at t = kT. Messages sent at the end of sample
  // k-1 are delivered after the faults of sample k, so a fault keyed to k acts on them.
  if (hook) hook->beforeSample(*this);  // faults
  s.refreshTopology();                  // effective graphs, spanning-tree verdict
  s.takePresence();                     // who is in the world for this sample's physics steps
  s.readChassis();                      // the bodies at kT, for the robots' phases
  if (s.onRobotClocks) return s.advanceOnRobotClocks();  // the same phases on each robot's clock
  State::RecordFrame frame;
  s.communicate();                      // deliver (xi_j[k], xidot_j[k-1], e_j[k-1])
  if (s.safety) {
    s.sense();                          // odometry and the true pose at kT
    s.estimate();                       // xidot_i[k], eq. 3
    s.reportIsolation();                // events when followers lose or regain all neighbours
    s.senseForSafety();                 // the bodies each robot's safety layer senses
    s.control();                        // u_i, e_i, wheel set points, eq. 4; the safety layer
    if (s.motorsModelled) s.issueMotorCommands();  // to the motors, through their latency
    frame = s.recordRobots();           // each robot's record at kT
  } else {
    frame = s.sampleRobotByRobot();     // the same phases, each robot through all in turn
  }
  s.recordTeam();                       // the team's maxima; contacts of the period before kT
  if (s.stopIfNotFinite()) {            // an overflowed state never reaches the physics
    s.recordTeamFromRecord(frame);
    s.proximity.publish(s.record, s.parallel);
    return false;
  }
  // The formation error and the chassis' distances need only this record: another
  // thread works them out while this one steps the physics (with one thread, first).
  s.parallel.alongside([&s, &frame] { s.recordTeamFromRecord(frame); },
                       [&s] {
                         s.broadcast();  // send xi_i[k+1] = xi_i[k] + T xidot_i[k]
                         for (int i = 0; i < s.def.stepsPerSample && !s.stopAsked(); ++i) {
                           s.actuate();      // motors and tyres
                           s.stepPhysics();  // Box2D: contacts, integration; contact events
                         }
                       });
  if (s.cutShort) return false;
  s.proximity.publish(s.record, s.parallel);  // each robot's nearest chassis, on its own thread
  ++s.sample;
  return true;
}

void Simulation::run(SampleHook* hook) {
  while (advance(hook)) {
  }
}

void Simulation::State::sense() {
  parallel.forEach(robots.size(), [this](std::size_t i) { senseRobot(i, 0.0); });
}

void Simulation::State::senseRobot(std::size_t i, double sinceStep) {
  RobotRuntime& r = robots[i];
  const RobotSeam& seam = seams.robots[i];
  if (!seam.present) return;
  // A robot on its own clock reads its encoders between physics steps: the wheel angles
  // are carried on at their spin to the sample's instant.
  if (sinceStep > 0.0) {
    r.odometry.update({r.wheels[0].angle + r.wheels[0].spin * sinceStep, r.wheels[1].angle + r.wheels[1].spin * sinceStep});
  } else {
    r.odometry.update({r.wheels[0].angle, r.wheels[1].angle});
  }
  if (def.pose == PoseSource::kTruth) {
    r.sensedPose = axlePoseOf(chassis[i], def.robots[i].type.axleOffset);
    r.sensedAxis = headingAxis(r.sensedPose.z());
    return;
  }
  // Sensor faults act here, between the encoders and the controller.
  r.accumulatedDrift += seam.odometryDrift * period();
  if (seam.odometryStuck) return;
  Eigen::Vector3d pose = r.odometry.pose() + seam.odometryBias + r.accumulatedDrift;
  if (seam.odometryNoise != Eigen::Vector3d::Zero()) {
    pose += Eigen::Vector3d(r.noise.normal() * seam.odometryNoise.x(), r.noise.normal() * seam.odometryNoise.y(),
                            r.noise.normal() * seam.odometryNoise.z());
  }
  r.sensedPose = pose;
  r.sensedAxis = headingAxis(pose.z());
}

Simulation::State::RecordFrame Simulation::State::sampleRobotByRobot() {
  // Without the safety layer (which senses every robot's pose before any robot's control),
  // no phase of a robot reads what a phase of another robot wrote in this sample: each
  // hears its neighbours through the messages already delivered. So each robot goes
  // through sensing, estimation, control, its record and its next message in one pass,
  // and its state is fetched from memory once rather than once a phase; the results are
  // the same.
  const double t = static_cast<double>(sample) * period();
  reference = referenceAt(t);
  const RecordFrame frame = beginRecord();
  parallel.forEach(robots.size(), [&](std::size_t i) {
    senseRobot(i, 0.0);
    estimateRobot(i, reference);
    controlRobot(i);
    if (motorsModelled) robots[i].motor.command(t, robots[i].wheelDrive.setPoint);
    recordRobot(i, frame);
    fillOutbox(i);  // xi_i[k+1], after the record of xi_i[k]
  });
  reportIsolation();
  return frame;
}

void Simulation::State::estimate() {
  reference = referenceAt(static_cast<double>(sample) * period());
  parallel.forEach(robots.size(), [this](std::size_t i) { estimateRobot(i, reference); });
}

void Simulation::State::estimateRobot(std::size_t i, const ReferenceSample& robotReference) {
  RobotRuntime& r = robots[i];
  const RobotSeam& seam = seams.robots[i];
  if (!seam.present || !seam.computes) {
    r.xidot.setZero();
    return;
  }
  if (scheme) {
    stepScheme(i, robotReference);
    return;
  }
  // Scratch of the thread that runs this robot, reused so the step allocates nothing.
  thread_local std::vector<NeighbourEstimate> neighbourEstimates;
  neighbourEstimates.clear();
  const auto inboxes = communication.estimationInboxes(static_cast<int>(i));
  const auto in = def.estimationGraph.inEdges(static_cast<int>(i));
  for (std::size_t e = 0; e < inboxes.size(); ++e) {
    if (!inboxes[e].fresh) continue;
    neighbourEstimates.push_back(
        {inboxes[e].message.xi, inboxes[e].message.xidot, leaders[static_cast<std::size_t>(in[e].from)] != 0});
  }
  const EstimatorRate rate =
      estimatorRate(r.role, r.xi, r.xidot, neighbourEstimates, robotReference, def.gamma, def.isolated);
  r.xidot = rate.xidot;
  isolatedNow[i] = rate.isolated;
}

void Simulation::State::reportIsolation() {
  SimEvent isolated, reconnected;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const bool now = isolatedNow[i] && inTeam(static_cast<int>(i));
    if (now == static_cast<bool>(reportedIsolated[i])) continue;
    reportedIsolated[i] = now;
    (now ? isolated : reconnected).robotIds.push_back(def.robots[i].id);
  }
  const double t = static_cast<double>(sample) * period();
  for (auto [event, kind] : {std::pair{&isolated, EventKind::kIsolated}, std::pair{&reconnected, EventKind::kReconnected}}) {
    if (event->robotIds.empty()) continue;
    event->sample = sample;
    event->t = t;
    event->kind = kind;
    events.push_back(std::move(*event));
  }
}

void Simulation::State::control() {
  // The safety layer solves each robot's barrier QP in one shared scratch: robot by robot.
  if (safety) {
    for (std::size_t i = 0; i < robots.size(); ++i) controlRobot(i);
    return;
  }
  parallel.forEach(robots.size(), [this](std::size_t i) { controlRobot(i); });
}

void Simulation::State::controlRobot(std::size_t i) {
  RobotRuntime& r = robots[i];
  const RobotSeam& seam = seams.robots[i];
  const RobotDef& robotDef = def.robots[i];
  record.robots[i].safetyCorrection = 0.0;
  r.wheelDrive.gain = seam.wheelGain;
  r.wheelDrive.locked = seam.wheelStuck;
  if (!seam.present) return;
  if (seam.motion == Motion::kHalted) {
    r.wheelDrive.setPoint = {0.0, 0.0};
    r.wheelDrive.locked = {true, true};  // motors off, brakes on: it stays where it stopped
    return;
  }
  if (seam.motion == Motion::kFrozen || !seam.computes) return;  // keeps its last set points
  if (scheme) {
    driveScheme(i);
    return;
  }
  thread_local std::vector<NeighbourError> neighbourErrors;  // as neighbourEstimates
  neighbourErrors.clear();
  const auto inboxes = communication.controlInboxes(static_cast<int>(i));
  const auto in = def.controlGraph.inEdges(static_cast<int>(i));
  for (std::size_t e = 0; e < inboxes.size(); ++e) {
    if (inboxes[e].fresh) neighbourErrors.push_back({inboxes[e].message.trackingError, in[e].weight});
  }
  const double d = robotDef.type.handOffset;
  const Vec2& axis = r.sensedAxis;
  const ControlOutput out = formationControl(r.xi, r.xidot, robotDef.offset, handPoint(r.sensedPose.head<2>(), axis, d),
                                             robotDef.alpha, neighbourErrors);
  r.error = out.error;
  // The safety layer changes u_i, never e_i: the neighbours' coupling sees the true error.
  const Vec2 command = safety ? filterCommand(i, out.command) : out.command;
  const WheelSpeeds wheels =
      wheelSpeeds(lineariseHandPoint(command, axis, d), robotDef.type.wheelBase,
                  robotDef.type.maxWheelSpeed * seam.topSpeedScale);
  r.wheelDrive.setPoint = {wheels.left, wheels.right};
  RobotRecord& rec = record.robots[i];
  rec.desiredPoint = out.desiredPoint;
  rec.command = command;
  rec.safetyCorrection = (command - out.command).norm();
}

bool Simulation::State::stopIfNotFinite() {
  // Each robot's pass checked its own record (present robots only); the first that failed
  // is found again with the reference's check, so the failure is the one a full scan finds.
  checkedRobots.resize(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) checkedRobots[i] = !recordRows[i].finite;
  failure = firstNonFinite(record, checkedRobots);
  if (!failure) return false;
  SimEvent event;
  event.sample = failure->sample;
  event.t = failure->t;
  event.kind = EventKind::kNonFinite;
  if (failure->robotId >= 0) event.robotIds.push_back(failure->robotId);
  event.quantity = failure->quantity;
  events.push_back(std::move(event));
  return true;
}

void Simulation::State::broadcast() {
  // Without the safety layer each robot's pass through the sample has filled its message.
  if (safety) parallel.forEach(robots.size(), [this](std::size_t i) { fillOutbox(i); });
  communication.sent(sample);
}

void Simulation::State::fillOutbox(std::size_t i) {
  if (scheme) {
    sendScheme(i);
    return;
  }
  RobotRuntime& r = robots[i];
  const RobotSeam& seam = seams.robots[i];
  if (seam.present && seam.computes) r.xi = integrateEstimate(r.xi, r.xidot, period());
  RobotMessage& m = communication.outgoing(sample, static_cast<int>(i));
  // A byzantine robot's messages carry a wrong estimate; its own stays right.
  m.xi = wrapState(r.xi + seam.sentEstimateError);
  m.xidot = r.xidot;
  m.trackingError = r.error;
}

const SimulationDef& Simulation::def() const { return state_->def; }
std::int64_t Simulation::sample() const { return state_->sample; }
std::int64_t Simulation::step() const { return state_->step; }
double Simulation::time() const { return static_cast<double>(state_->step) * state_->def.physicsStep; }
bool Simulation::finished() const {
  return state_->failure || state_->cutShort || state_->sample >= state_->def.totalSamples();
}
void Simulation::setStopFlag(const std::atomic<bool>* stop) { state_->stop = stop; }
bool Simulation::cutShort() const { return state_->cutShort; }
const std::optional<SimulationFailure>& Simulation::failure() const { return state_->failure; }
const SampleRecord& Simulation::lastRecord() const { return state_->record; }

std::vector<SimEvent> Simulation::takeEvents() {
  std::vector<SimEvent> out;
  out.swap(state_->events);
  return out;
}

MetricSummary Simulation::teamSummary(Metric metric) const {
  return state_->teamMetrics[static_cast<int>(metric)].summary();
}

MetricSummary Simulation::robotSummary(int robotIndex, Metric metric) const {
  assert(metric != Metric::kFormationError);
  return state_->robots[robotIndex].metrics[metricSlot(metric)].summary();
}

Seams& Simulation::seams() { return state_->seams; }
const Seams& Simulation::seams() const { return state_->seams; }
Role Simulation::role(int robotIndex) const { return state_->robots[robotIndex].role; }

void Simulation::setRole(int robotIndex, Role role) {
  RobotRuntime& r = state_->robots[robotIndex];
  if (role == Role::kLeader && r.role != Role::kLeader) r.becameLeader = true;
  if (role != Role::kLeader) r.becameLeader = false;
  r.role = role;
  state_->leaders[static_cast<std::size_t>(robotIndex)] = role == Role::kLeader;
  state_->seams.topologyChanged = true;
}

void Simulation::overrideReference(const std::optional<ReferenceSample>& reference) {
  state_->referenceOverride = reference;
}

void Simulation::appendReferenceHold(const ReferenceHold& hold) {
  State& s = *state_;
  assert(hold.t + ReferenceTrajectory::kHoldTimeTolerance >= static_cast<double>(s.sample) * s.period());
  s.trajectory.addHold(hold);
  s.def.trajectory.holds = s.trajectory.def().holds;
}

int Simulation::messageHistory() const { return state_->communication.history(); }
void Simulation::reserveMessageHistory(int samples) { state_->communication.growHistory(samples); }

}  // namespace formsim::engine
