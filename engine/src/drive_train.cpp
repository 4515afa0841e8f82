#include <formsim/engine/drive_train.hpp>

#include <algorithm>
#include <cmath>

namespace formsim::engine {

namespace {
constexpr int kIterations = 4;  // sequential-impulse sweeps; 4 settle two coupled wheels

double crossZ(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Adds `delta` to an accumulated impulse clamped to [-limit, limit]; returns what was applied.
double clampAccumulate(double& accumulated, double delta, double limit) {
  const double next = std::clamp(accumulated + delta, -limit, limit);
  const double applied = next - accumulated;
  accumulated = next;
  return applied;
}
}  // namespace

DriveTrainParams makeDriveTrainParams(const RobotTypeDef& type, double floorFriction,
                                      double gravity, double physicsStep) {
  DriveTrainParams p;
  p.invMass = 1.0 / type.mass;
  // A uniform box, as Box2D computes it for the chassis fixture.
  const double inertia = type.mass * (type.length * type.length + type.width * type.width) / 12.0;
  p.invInertia = 1.0 / inertia;
  p.wheelRadius = type.wheelDiameter / 2;
  p.invWheelInertia = 1.0 / type.wheelInertia;
  p.halfBase = type.wheelBase / 2;
  p.axleOffset = type.axleOffset;
  const double normalLoad = type.mass * gravity * type.driveLoadShare / 2;
  p.gripLimit = floorFriction * normalLoad;
  p.rollingLimit = type.rollingResistance * normalLoad * p.wheelRadius;
  p.torqueLimit = type.motorTorque;
  p.servoBlend = type.motorTimeConstant > 0 ? std::min(1.0, physicsStep / type.motorTimeConstant) : 1.0;
  return p;
}

DriveResult solveDriveTrain(const DriveTrainParams& params, double cosHeading, double sinHeading,
                            const ChassisVelocity& chassis, std::array<WheelState, 2>& wheels,
                            const WheelDrive& drive, double physicsStep) {
  const Vec2 forward{cosHeading, sinHeading};
  const Vec2 lateral{-sinHeading, cosHeading};
  const double radius = params.wheelRadius;
  const double h = physicsStep;

  struct Contact {
    Vec2 arm;            // from the centre of mass to the contact point
    double longMass;     // effective mass of the tyre's rolling direction
    double latMass;      // effective mass across it
    double target;       // rad/s the servo aims for this step
    double motorLimit;   // N m s
    double motor = 0.0, rolling = 0.0, longitudinal = 0.0, sideways = 0.0;  // accumulated
  };
  std::array<Contact, 2> contacts;
  DriveResult result;
  Vec2 v = chassis.linear;
  double w = chassis.angular;
  for (int k = 0; k < 2; ++k) {
    // Left wheel on the chassis' +y side, right on -y.
    const double side = k == 0 ? params.halfBase : -params.halfBase;
    Contact& c = contacts[k];
    c.arm = params.axleOffset * forward + side * lateral;
    const double rf = crossZ(c.arm, forward);
    const double rn = crossZ(c.arm, lateral);
    const double wheelTerm = drive.locked[k] ? 0.0 : radius * radius * params.invWheelInertia;
    c.longMass = 1.0 / (wheelTerm + params.invMass + rf * rf * params.invInertia);
    c.latMass = 1.0 / (params.invMass + rn * rn * params.invInertia);
    if (drive.locked[k]) {
      wheels[k].spin = 0.0;
      wheels[k].servoTarget = 0.0;
    }
    const double command = drive.gain[k] * drive.setPoint[k] / radius;
    // The speed servo follows its set point with a first-order response and, like a real
    // motor controller with integral action, holds that speed against any load the
    // torque limit allows.
    wheels[k].servoTarget += (command - wheels[k].servoTarget) * params.servoBlend;
    c.target = drive.locked[k] ? 0.0 : wheels[k].servoTarget;
    c.motorLimit = params.torqueLimit * drive.gain[k] * h;
    const Vec2 contactVelocity = v + w * Vec2(-c.arm.y(), c.arm.x());
    result.slip[k] = wheels[k].spin * radius - forward.dot(contactVelocity);
  }

  const double gripLimit = params.gripLimit * h;
  const double rollingLimit = params.rollingLimit * h;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    for (int k = 0; k < 2; ++k) {
      Contact& c = contacts[k];
      double& spin = wheels[k].spin;
      if (!drive.locked[k]) {
        // Motor: drive the wheel to its target speed within the torque limit; then
        // rolling resistance, a bounded torque against the wheel's turning.
        spin += params.invWheelInertia *
                clampAccumulate(c.motor, -(spin - c.target) / params.invWheelInertia, c.motorLimit);
        spin += params.invWheelInertia *
                clampAccumulate(c.rolling, -spin / params.invWheelInertia, rollingLimit);
      }
      // Tyre: remove the rolling slip and the sideways sliding, within the friction circle.
      const Vec2 contactVelocity = v + w * Vec2(-c.arm.y(), c.arm.x());
      const double rollingSlip = spin * radius - forward.dot(contactVelocity);
      const double sideways = lateral.dot(contactVelocity);
      double nextLong = c.longitudinal + rollingSlip * c.longMass;
      double nextSide = c.sideways - sideways * c.latMass;
      const double magnitude = std::hypot(nextLong, nextSide);
      if (magnitude > gripLimit) {
        nextLong *= gripLimit / magnitude;
        nextSide *= gripLimit / magnitude;
      }
      const double dLong = nextLong - c.longitudinal;
      const double dSide = nextSide - c.sideways;
      c.longitudinal = nextLong;
      c.sideways = nextSide;
      const Vec2 impulse = dLong * forward + dSide * lateral;
      v += params.invMass * impulse;
      w += params.invInertia * crossZ(c.arm, impulse);
      if (!drive.locked[k]) spin -= radius * dLong * params.invWheelInertia;
    }
  }
  for (auto& wheel : wheels) wheel.angle += wheel.spin * h;
  result.linearImpulse = (v - chassis.linear) / params.invMass;
  result.angularImpulse = (w - chassis.angular) / params.invInertia;
  return result;
}

}  // namespace formsim::engine
