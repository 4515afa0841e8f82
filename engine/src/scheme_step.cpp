// A scheme of its own (scheme.hpp) inside the lock-step sample: each robot's step sees
// what that robot may know (its sensed pose, its role, the reference if it reads it, the
// messages its in-links last delivered) and its decision goes through the same wheels,
// safety layer and message history as the paper's scheme, so every fault acts on it alike.
#include "simulation_state.hpp"

#include "feedback_linearisation.hpp"

#include <algorithm>
#include <cassert>

namespace formsim::engine {

namespace {

// Robot i's in-edges on one graph as the scheme sees them.
void receivedOn(int g, const Digraph& graph, const CommunicationLayer& communication, const std::vector<char>& leaders,
                const SimulationDef& def, int robot, std::vector<ReceivedMessage>& out) {
  out.clear();
  const auto in = graph.inEdges(robot);
  const int size = communication.payloadSize(g);
  const std::span<const double> payloads = communication.inboxPayloads(g, robot);
  for (std::size_t e = 0; e < in.size(); ++e) {
    ReceivedMessage m;
    m.sender = in[e].from;
    m.senderId = def.robots[static_cast<std::size_t>(m.sender)].id;
    m.senderIsLeader = leaders[static_cast<std::size_t>(m.sender)] != 0;
    m.weight = in[e].weight;
    if (g == 0) {
      const EstimationInbox& inbox = communication.estimationInboxes(robot)[e];
      m.sentAt = inbox.message.sentAt;
      m.fresh = inbox.fresh;
    } else {
      const ControlInbox& inbox = communication.controlInboxes(robot)[e];
      m.sentAt = inbox.message.sentAt;
      m.fresh = inbox.fresh;
    }
    m.payload = payloads.subspan(e * static_cast<std::size_t>(size), static_cast<std::size_t>(size));
    out.push_back(m);
  }
}

}  // namespace

void Simulation::State::startScheme() {
  scheme = def.scheme.get();
  layout = scheme->layout();
  schemeStateSize = scheme->stateSize();
  const std::size_t n = robots.size();
  const auto sizeE = static_cast<std::size_t>(layout.estimationSize), sizeC = static_cast<std::size_t>(layout.controlSize);
  schemeState.assign(n * static_cast<std::size_t>(schemeStateSize), 0.0);
  pendingMessages.assign(n * (sizeE + sizeC), 0.0);
  decisions.assign(n, SchemeDecision{});
  record.schemeColumns = scheme->columns();
  record.schemeValues.assign(n * record.schemeColumns.size(), 0.0);
  std::array<std::vector<double>, 2> initial{std::vector<double>(n * sizeE), std::vector<double>(n * sizeC)};
  for (std::size_t i = 0; i < n; ++i) {
    const RobotStart start{static_cast<int>(i), &def.robots[i], &def};
    const std::span<double> state = std::span(schemeState).subspan(i * static_cast<std::size_t>(schemeStateSize),
                                                                  static_cast<std::size_t>(schemeStateSize));
    const std::span<double> pending = std::span(pendingMessages).subspan(i * (sizeE + sizeC), sizeE + sizeC);
    scheme->start(start, state, robots[i].xi, pending.first(sizeE), pending.last(sizeC));
    std::copy_n(pending.begin(), sizeE, initial[0].begin() + static_cast<std::ptrdiff_t>(i * sizeE));
    std::copy_n(pending.begin() + static_cast<std::ptrdiff_t>(sizeE), sizeC, initial[1].begin() + static_cast<std::ptrdiff_t>(i * sizeC));
  }
  communication.carryPayloads({layout.estimationSize, layout.controlSize}, std::move(initial));
}

void Simulation::State::stepScheme(std::size_t i, const ReferenceSample& reference) {
  RobotRuntime& r = robots[i];
  const RobotDef& robotDef = def.robots[i];
  // Scratch of the thread that runs this robot, reused so the step allocates nothing.
  thread_local std::vector<ReceivedMessage> estimation, control;
  receivedOn(0, def.estimationGraph, communication, leaders, def, static_cast<int>(i), estimation);
  receivedOn(1, def.controlGraph, communication, leaders, def, static_cast<int>(i), control);
  RobotView view;
  view.robot = static_cast<int>(i);
  view.id = robotDef.id;
  view.t = static_cast<double>(sample) * period();
  view.role = r.role;
  view.pose = r.sensedPose;
  view.handPoint = handPoint(r.sensedPose.head<2>(), r.sensedAxis, robotDef.type.handOffset);
  for (int w = 0; w < 2; ++w) view.wheelSpeed[static_cast<std::size_t>(w)] = r.wheels[w].spin * r.drive->wheelRadius;
  if (r.role == Role::kLeader || scheme->readsReferenceEverywhere()) view.reference = reference;
  view.def = &robotDef;
  view.sim = &def;
  view.estimation = estimation;
  view.control = control;
  const auto sizeE = static_cast<std::size_t>(layout.estimationSize), sizeC = static_cast<std::size_t>(layout.controlSize);
  const std::span<double> pending = std::span(pendingMessages).subspan(i * (sizeE + sizeC), sizeE + sizeC);
  RobotOutput out;
  out.estimationMessage = pending.first(sizeE);
  out.controlMessage = pending.last(sizeC);
  out.estimate = r.xi;
  const std::size_t m = record.schemeColumns.size();
  out.columns = std::span(record.schemeValues).subspan(i * m, m);
  scheme->step(view,
               std::span(schemeState).subspan(i * static_cast<std::size_t>(schemeStateSize), static_cast<std::size_t>(schemeStateSize)),
               out);
  r.xi = out.estimate;
  r.xidot = out.estimateRate;
  isolatedNow[i] = out.isolated;
  decisions[i] = {out.mode, out.command, out.desiredPoint};
}

void Simulation::State::driveScheme(std::size_t i) {
  RobotRuntime& r = robots[i];
  const RobotDef& robotDef = def.robots[i];
  const RobotSeam& seam = seams.robots[i];
  const SchemeDecision& decision = decisions[i];
  const double d = robotDef.type.handOffset;
  const Vec2& axis = r.sensedAxis;
  r.error = handPoint(r.sensedPose.head<2>(), axis, d) - decision.desiredPoint;
  RobotRecord& rec = record.robots[i];
  rec.desiredPoint = decision.desiredPoint;
  UnicycleCommand unicycle{decision.command.x(), decision.command.y()};
  Vec2 handVelocity = decision.command;
  if (decision.mode == CommandMode::kUnicycle) {
    // The hand point's velocity of (v, omega), for the safety layer and the record.
    handVelocity = unicycle.v * axis + d * unicycle.omega * perpendicular(axis);
  }
  const Vec2 command = safety ? filterCommand(i, handVelocity) : handVelocity;
  if (decision.mode == CommandMode::kHandPoint || safety) unicycle = lineariseHandPoint(command, axis, d);
  const WheelSpeeds wheels = wheelSpeeds(unicycle, robotDef.type.wheelBase, robotDef.type.maxWheelSpeed * seam.topSpeedScale);
  r.wheelDrive.setPoint = {wheels.left, wheels.right};
  rec.command = command;
  rec.safetyCorrection = (command - handVelocity).norm();
}

void Simulation::State::sendScheme(std::size_t i) {
  const RobotSeam& seam = seams.robots[i];
  const auto sizeE = static_cast<std::size_t>(layout.estimationSize), sizeC = static_cast<std::size_t>(layout.controlSize);
  const std::span<const double> pending = std::span(pendingMessages).subspan(i * (sizeE + sizeC), sizeE + sizeC);
  communication.outgoing(sample, static_cast<int>(i));  // the stamp
  const std::array<std::span<double>, 2> out{communication.outgoingPayload(0, sample, static_cast<int>(i)),
                                             communication.outgoingPayload(1, sample, static_cast<int>(i))};
  std::copy_n(pending.begin(), sizeE, out[0].begin());
  std::copy_n(pending.begin() + static_cast<std::ptrdiff_t>(sizeE), sizeC, out[1].begin());
  // A byzantine robot's messages carry a wrong estimate; its own stays right.
  if (layout.estimateField >= 0 && seam.sentEstimateError != FormationState::Zero()) {
    const std::span<double> fields = out[static_cast<std::size_t>(layout.estimateGraph)].subspan(
        static_cast<std::size_t>(layout.estimateField), 3);
    const FormationState falsified = wrapState(FormationState(fields[0], fields[1], fields[2]) + seam.sentEstimateError);
    for (std::size_t k = 0; k < 3; ++k) fields[k] = falsified[static_cast<Eigen::Index>(k)];
  }
}

}  // namespace formsim::engine
