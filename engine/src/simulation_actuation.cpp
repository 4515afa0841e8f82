// The robots' side of the physics steps (docs/spec.md, sections 4 and 7.4): set points to
// the motors, then in every physics step each robot's drive train, solved a batch of
// robots at a time (drive_train.hpp), and its impulses on the chassis.
#include "simulation_state.hpp"

#include <box2d/box2d.h>

#include <algorithm>

namespace formsim::engine {

void Simulation::State::issueMotorCommands() {
  const double t = static_cast<double>(sample) * period();
  parallel.forEach(robots.size(), [this, t](std::size_t i) {
    robots[i].motor.command(t, robots[i].wheelDrive.setPoint);
  });
}

void Simulation::State::takePresence() {
  // Faults and a live session change seams between samples, never during one.
  for (std::size_t i = 0; i < robots.size(); ++i) inWorld[i] = seams.robots[i].present;
}

void Simulation::State::actuate() {
  // Each robot pushes only its own body, so the robots' drive trains run in parallel, a
  // batch of neighbouring robots at a time; Box2D's step that follows stays on this thread.
  // On several threads the drive trains read the bodies' copy and leave their impulses for
  // this thread to apply: the bodies' memory stays with the core that steps them.
  const bool viaCopies = parallel.concurrent();
  if (viaCopies && chassisStep != step) readChassis();
  const std::size_t batches = (robots.size() + kDriveTrainLanes - 1) / kDriveTrainLanes;
  parallel.forEach(batches, [this, viaCopies](std::size_t batch) { actuateBatch(batch, viaCopies); });
  if (viaCopies) applyImpulses();
}

void Simulation::State::actuateBatch(std::size_t batch, bool viaCopies) {
  const double h = def.physicsStep;
  const std::size_t begin = batch * kDriveTrainLanes, end = std::min(robots.size(), begin + kDriveTrainLanes);
  DriveTrainLane lane[kDriveTrainLanes];
  WheelDrive shaped[kDriveTrainLanes];
  std::size_t robot[kDriveTrainLanes];
  int count = 0;
  prefetchBatch(batch, viaCopies);
  for (std::size_t i = begin; i < end; ++i) {
    RobotRuntime& r = robots[i];
    if (!inWorld[i]) continue;
    const ChassisState c = viaCopies ? chassis[i] : chassisOf(*bodies[i]);
    // Modelled motors (section 7.4) take the commanded set point late and at a bounded rate.
    if (motorsModelled) {
      shaped[count] = r.wheelDrive;
      shaped[count].setPoint = r.motor.setPointAt(static_cast<double>(step) * h, h);
    }
    lane[count] = {r.drive, c.cosAngle, c.sinAngle, {{c.vx, c.vy}, c.angularVelocity}, &r.wheels,
                   motorsModelled ? &shaped[count] : &r.wheelDrive};
    robot[count++] = i;
  }
  DriveResult result[kDriveTrainLanes];
  solveDriveTrains(lane, count, h, result);
  for (int l = 0; l < count; ++l) {
    const DriveResult& d = result[l];
    RobotRuntime& r = robots[robot[l]];
    r.slip = d.slip;
    const ChassisImpulse impulse{static_cast<float>(d.linearImpulse.x()), static_cast<float>(d.linearImpulse.y()),
                                 static_cast<float>(d.angularImpulse),
                                 d.linearImpulse.squaredNorm() > 0.0 || d.angularImpulse != 0.0};
    if (viaCopies) {
      impulses[robot[l]] = impulse;
    } else {
      apply(*bodies[robot[l]], impulse);
    }
  }
}

void Simulation::State::prefetchBatch(std::size_t batch, bool viaCopies) const {
  // A team too large for the cache waits on memory for each robot's Box2D body and runtime
  // state: ask for the bodies (pose and velocity, their first two lines) of a batch a
  // little ahead while this one is solved, and for the runtime state (wheels, set points,
  // slip) further ahead. The bodies' copy is read in order, which the processor foresees.
  constexpr std::size_t kBodiesAhead = 1, kStateAhead = 2;
  const std::size_t n = robots.size(), lanes = kDriveTrainLanes;
  const std::size_t bodies = (batch + kBodiesAhead) * lanes, states = (batch + kStateAhead) * lanes;
  for (std::size_t i = bodies; !viaCopies && i < std::min(n, bodies + lanes); ++i) prefetchBody(i);
  for (std::size_t i = states; i < std::min(n, states + lanes); ++i) {
    const char* state = reinterpret_cast<const char*>(&robots[i]);
    __builtin_prefetch(state);
    __builtin_prefetch(state + 64);
    __builtin_prefetch(state + 128);
    if (motorsModelled) __builtin_prefetch(state + 192);  // the motor's queue follows
  }
}

void Simulation::State::prefetchBody(std::size_t i) const {
  const char* body = reinterpret_cast<const char*>(bodies[i]);
  __builtin_prefetch(body);
  __builtin_prefetch(body + 64);
}

void Simulation::State::apply(b2Body& body, const ChassisImpulse& impulse) {
  if (!impulse.any) return;
  body.ApplyLinearImpulseToCenter(b2Vec2(impulse.x, impulse.y), true);
  body.ApplyAngularImpulse(impulse.angular, true);
}

void Simulation::State::applyImpulses() {
  // Only robots in the world had a drive train solved, and so an impulse written, this step.
  constexpr std::size_t kAhead = 8;  // bodies asked for ahead of their turn
  const std::size_t n = robots.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) prefetchBody(i + kAhead);
    if (inWorld[i]) apply(*bodies[i], impulses[i]);
  }
}

ChassisState chassisOf(const b2Body& body) {
  const b2Transform& x = body.GetTransform();
  const b2Vec2& v = body.GetLinearVelocity();
  return {x.p.x, x.p.y, x.q.c, x.q.s, body.GetAngle(), v.x, v.y, body.GetAngularVelocity()};
}

void Simulation::State::readChassis() {
  constexpr std::size_t kAhead = 8;
  const std::size_t n = robots.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) prefetchBody(i + kAhead);
    chassis[i] = chassisOf(*bodies[i]);
  }
  chassisStep = step;
}

}  // namespace formsim::engine
