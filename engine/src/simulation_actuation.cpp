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
  const double h = def.physicsStep;
  const std::size_t n = robots.size(), lanes = kDriveTrainLanes;
  parallel.forEach((n + lanes - 1) / lanes, [this, h, n, lanes](std::size_t batch) {
    DriveTrainLane lane[kDriveTrainLanes];
    WheelDrive shaped[kDriveTrainLanes];
    std::size_t robot[kDriveTrainLanes];
    int count = 0;
    prefetchBatch(batch);
    for (std::size_t i = batch * lanes; i < std::min(n, (batch + 1) * lanes); ++i) {
      RobotRuntime& r = robots[i];
      if (!inWorld[i]) continue;
      const b2Vec2 v = r.body->GetLinearVelocity();
      const b2Rot& q = r.body->GetTransform().q;
      // Modelled motors (section 7.4) take the commanded set point late and at a bounded rate.
      if (motorsModelled) {
        shaped[count] = r.wheelDrive;
        shaped[count].setPoint = r.motor.setPointAt(static_cast<double>(step) * h, h);
      }
      lane[count] = {r.drive, q.c, q.s, {{v.x, v.y}, r.body->GetAngularVelocity()}, &r.wheels,
                     motorsModelled ? &shaped[count] : &r.wheelDrive};
      robot[count++] = i;
    }
    DriveResult result[kDriveTrainLanes];
    solveDriveTrains(lane, count, h, result);
    for (int l = 0; l < count; ++l) applyDrive(robots[robot[l]], result[l]);
  });
}

void Simulation::State::prefetchBatch(std::size_t batch) const {
  // A team too large for the cache waits on memory for each robot's Box2D body: ask for
  // the bodies (pose and velocity, their first two lines) of a batch a little ahead while
  // this one is solved, and further ahead for the runtime state that holds their pointers.
  constexpr std::size_t kBodiesAhead = 2, kStateAhead = 4;
  const std::size_t n = robots.size(), lanes = kDriveTrainLanes;
  const std::size_t bodies = (batch + kBodiesAhead) * lanes, states = (batch + kStateAhead) * lanes;
  for (std::size_t i = bodies; i < std::min(n, bodies + lanes); ++i) {
    const char* body = reinterpret_cast<const char*>(robots[i].body);
    __builtin_prefetch(body);
    __builtin_prefetch(body + 64);
  }
  for (std::size_t i = states; i < std::min(n, states + lanes); ++i) {
    const char* state = reinterpret_cast<const char*>(&robots[i]);
    __builtin_prefetch(state);
    __builtin_prefetch(state + 64);
    __builtin_prefetch(state + 128);
    if (motorsModelled) __builtin_prefetch(state + 192);  // the motor's queue follows
  }
}

void Simulation::State::applyDrive(RobotRuntime& r, const DriveResult& result) {
  r.slip = result.slip;
  if (result.linearImpulse.squaredNorm() > 0.0 || result.angularImpulse != 0.0) {
    r.body->ApplyLinearImpulseToCenter(
        b2Vec2(static_cast<float>(result.linearImpulse.x()), static_cast<float>(result.linearImpulse.y())), true);
    r.body->ApplyAngularImpulse(static_cast<float>(result.angularImpulse), true);
  }
}

}  // namespace formsim::engine
