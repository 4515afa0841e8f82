// The step of robots that run on their own clocks (docs/spec.md, section 7): the phases of
// the lock-step sample (sense, estimate, control, send), each robot at its own sample
// instants, interleaved with the physics steps in time order, and messages delivered in
// continuous time. Faults and the record still come once per controller period, at kT.
#include "simulation_state.hpp"

#include <algorithm>
#include <functional>

namespace formsim::engine {

namespace {
// Orders the clock queue as a min-heap of (start, robot): the order never depends on the heap.
constexpr std::greater<std::pair<double, int>> kLaterSample;
}  // namespace

void Simulation::State::startRobotClocks() {
  onRobotClocks = true;
  motorsModelled = true;  // a sample's commands leave at its end, which an overrun delays
  const ExecutionDef& execution = def.execution;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotRuntime& r = robots[i];
    const auto index = static_cast<std::uint64_t>(i);
    r.clock = RobotClock(execution.clock, period(), Random::stream(def.seed, StreamPurpose::kClockParameters, index),
                         Random::stream(def.seed, StreamPurpose::kSampleTiming, index));
    r.lastClock = r.clock.read(0.0);
  }
  channels = MessageChannels(def.estimationGraph, def.controlGraph, execution.messages, period(), def.seed);
  std::vector<RobotMessage> initial(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) initial[i].xi = robots[i].xi;
  channels.holdInitial(initial, seams);
  clockQueue.clear();
  for (std::size_t i = 0; i < robots.size(); ++i) clockQueue.emplace_back(robots[i].clock.nextStart(), static_cast<int>(i));
  std::make_heap(clockQueue.begin(), clockQueue.end(), kLaterSample);
}

FormationState Simulation::State::estimateAtRecord(std::size_t i) const {
  const RobotRuntime& r = robots[i];
  const RobotSeam& seam = seams.robots[i];
  if (!seam.present || !seam.computes) return r.xi;
  const double elapsed = r.clock.read(static_cast<double>(sample) * period()) - r.lastClock;
  return integrateEstimate(r.xi, r.xidot, elapsed);
}

bool Simulation::State::advanceOnRobotClocks() {
  // Faults and the topology verdict came first (advance()); the record is of the state at
  // kT, before any robot samples in this period.
  reference = referenceAt(static_cast<double>(sample) * period());
  reportIsolation();
  recordSample();
  if (stopIfNotFinite()) return false;
  const double h = def.physicsStep;
  for (int n = 0; n < def.stepsPerSample; ++n) {
    const double stepStart = static_cast<double>(step) * h;
    const double stepEnd = stepStart + h;
    auto due = [&] { return !clockQueue.empty() && clockQueue.front().first < stepEnd; };
    // The safety layer senses the bodies once per physics step in which robots sample:
    // each sees the others as they were at the step's start, at most h before its sample.
    if (safety && due()) senseForSafety();
    // Earliest start first, equal starts by robot index; a robot whose next sample still
    // falls in this step (a period no longer than h) comes round again.
    while (due()) {
      std::pop_heap(clockQueue.begin(), clockQueue.end(), kLaterSample);
      const int i = clockQueue.back().second;
      runRobotSample(static_cast<std::size_t>(i), stepStart);
      clockQueue.back().first = robots[i].clock.nextStart();
      std::push_heap(clockQueue.begin(), clockQueue.end(), kLaterSample);
    }
    actuate();
    stepPhysics();
  }
  ++sample;
  return true;
}

void Simulation::State::runRobotSample(std::size_t i, double stepStart) {
  RobotRuntime& r = robots[i];
  const RobotSeam& seam = seams.robots[i];
  const SampleTiming timing = r.clock.take();
  // What the robot measures as the time since its last sample, on its own clock.
  const double elapsed = timing.clock - r.lastClock;
  r.lastClock = timing.clock;
  if (!seam.present) return;  // not in the world: its clock runs on, nothing else
  channels.deliver(static_cast<int>(i), timing.start, communication, seams);
  // The estimator integrates its last rate over the measured elapsed time, then takes the
  // new rate of eq. 3 with xi_d at its own clock's time.
  if (seam.computes) r.xi = integrateEstimate(r.xi, r.xidot, elapsed);
  senseRobot(i, timing.start - stepStart);
  // Only a leader reads xi_d, at its own clock's time.
  estimateRobot(i, r.role == Role::kLeader ? referenceAt(timing.clock) : reference);
  controlRobot(i);
  r.motor.command(timing.outputsAt, r.wheelDrive.setPoint);
  RobotMessage message;
  const FormationState sent = def.execution.messages.estimate == SentEstimate::kPredicted
                                  ? integrateEstimate(r.xi, r.xidot, period())
                                  : r.xi;
  // A byzantine robot's messages carry a wrong estimate; its own stays right.
  message.xi = wrapState(sent + seam.sentEstimateError);
  message.xidot = r.xidot;
  message.trackingError = r.error;
  message.sentAt = r.samplesTaken++;
  channels.send(static_cast<int>(i), timing.outputsAt, message, seams);
}

}  // namespace formsim::engine
