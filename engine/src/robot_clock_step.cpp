// The step of robots that run on their own clocks (docs/spec.md, section 7): the phases of
// the lock-step sample (sense, estimate, control, send), each robot at its own sample
// instants, interleaved with the physics steps in time order, and messages delivered in
// continuous time. Faults and the record still come once per controller period, at kT.
#include "simulation_state.hpp"

#include <algorithm>

namespace formsim::engine {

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
  nextStarts.clear();
  for (const RobotRuntime& r : robots) nextStarts.push_back(r.clock.nextStart());
  dueSamples.reserve(robots.size());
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
    if (stopAsked()) return false;
    const double stepStart = static_cast<double>(step) * h;
    const double stepEnd = stepStart + h;
    // The samples that start in this step, earliest first, equal starts by robot index.
    dueSamples.clear();
    for (std::size_t i = 0; i < nextStarts.size(); ++i) {
      if (nextStarts[i] < stepEnd) dueSamples.emplace_back(nextStarts[i], static_cast<int>(i));
    }
    std::sort(dueSamples.begin(), dueSamples.end());
    // The safety layer senses the bodies once per physics step in which robots sample:
    // each sees the others as they were at the step's start, at most h before its sample.
    if (safety && !dueSamples.empty()) senseForSafety();
    for (std::size_t k = 0; k < dueSamples.size(); ++k) {
      const int i = dueSamples[k].second;
      if (k + 1 < dueSamples.size()) prefetchSample(static_cast<std::size_t>(dueSamples[k + 1].second));
      runRobotSample(static_cast<std::size_t>(i), stepStart);
      nextStarts[static_cast<std::size_t>(i)] = robots[i].clock.nextStart();
      // A robot whose next sample still falls in this step (a period no longer than h)
      // takes its place among those still to come.
      if (nextStarts[static_cast<std::size_t>(i)] < stepEnd) {
        const std::pair<double, int> again{nextStarts[static_cast<std::size_t>(i)], i};
        dueSamples.insert(std::upper_bound(dueSamples.begin() + static_cast<std::ptrdiff_t>(k) + 1, dueSamples.end(), again),
                          again);
      }
    }
    actuate();
    stepPhysics();
  }
  ++sample;
  return true;
}

namespace {
template <typename T>
void prefetchAll(const T& object) {
  const char* bytes = reinterpret_cast<const char*>(&object);
  for (std::size_t offset = 0; offset < sizeof(T); offset += 64) __builtin_prefetch(bytes + offset);
}
}  // namespace

void Simulation::State::prefetchSample(std::size_t i) const {
  // A robot's state spans a few dozen cache lines in several arrays, and its links lie
  // elsewhere again: samples in time order visit robots in no order memory favours.
  prefetchAll(robots[i]);
  prefetchAll(def.robots[i]);
  prefetchAll(seams.robots[i]);
  prefetchAll(record.robots[i]);
  channels.prefetchFor(static_cast<int>(i));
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
  chassis[i] = chassisOf(*bodies[i]);  // as the step now under way began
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
