// The drive train: speed servos with a torque limit, tyres bounded by friction, lateral
// grip, rolling resistance (docs/spec.md, section 4). Tested on a point-mass chassis integrated
// here, and through the Simulation where the seams matter.
#include "test_scenes.hpp"

#include "drive_train.hpp"
#include <formsim/engine/simulation.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace formsim::engine;

namespace {

constexpr double kH = 0.01;  // s, physics step

// A rigid chassis with the drive train's own mass and inertia, integrated semi-implicitly.
struct Chassis {
  DriveTrainParams params;
  Vec2 position{0.0, 0.0};
  double heading = 0.0;
  ChassisVelocity velocity;
  std::array<WheelState, 2> wheels;
  DriveResult last;

  explicit Chassis(const RobotTypeDef& type = amigoBotType(), double floorFriction = 0.8)
      : params(makeDriveTrainParams(type, floorFriction, 9.81, kH)) {}

  void step(const WheelDrive& drive) {
    last = solveDriveTrain(params, std::cos(heading), std::sin(heading), velocity, wheels, drive, kH);
    velocity.linear += params.invMass * last.linearImpulse;
    velocity.angular += params.invInertia * last.angularImpulse;
    position += kH * velocity.linear;
    heading += kH * velocity.angular;
  }
  double forwardSpeed() const { return velocity.linear.dot(Vec2(std::cos(heading), std::sin(heading))); }
  double sidewaysSpeed() const { return velocity.linear.dot(Vec2(-std::sin(heading), std::cos(heading))); }
};

WheelDrive both(double speed) {
  WheelDrive d;
  d.setPoint = {speed, speed};
  return d;
}

}  // namespace

TEST(DriveTrain, ParamsFromTheType) {
  // AmigoBot on mu = 0.8: normal load per wheel 3.6 * 9.81 * 0.8 / 2 = 14.1264 N,
  // grip 0.8 * 14.1264 = 11.3011 N, rolling torque 0.015 * 14.1264 * 0.05 = 0.0105948 N m,
  // box inertia 3.6 (0.33^2 + 0.28^2) / 12 = 0.05619 kg m^2, servo blend 0.01 / 0.02 = 0.5.
  const DriveTrainParams p = makeDriveTrainParams(amigoBotType(), 0.8, 9.81, kH);
  EXPECT_NEAR(p.gripLimit, 0.8 * 14.1264, 1e-9);
  EXPECT_NEAR(p.rollingLimit, 0.015 * 14.1264 * 0.05, 1e-12);
  EXPECT_NEAR(1.0 / p.invInertia, 3.6 * (0.33 * 0.33 + 0.28 * 0.28) / 12, 1e-12);
  EXPECT_NEAR(1.0 / p.invMass, 3.6, 1e-12);
  EXPECT_NEAR(p.servoBlend, 0.5, 1e-15);
  EXPECT_NEAR(p.halfBase, 0.13, 1e-15);
  EXPECT_NEAR(p.wheelRadius, 0.05, 1e-15);
}

TEST(DriveTrain, GentleCommandIsReachedWithoutSlip) {
  // 0.3 m/s on both wheels, well inside torque and grip: after 2 s the chassis moves
  // straight at (about, see the next test) the set point and the tyres do not slip.
  Chassis c;
  for (int k = 0; k < 200; ++k) c.step(both(0.3));
  EXPECT_NEAR(c.forwardSpeed(), 0.3, 0.01);
  EXPECT_NEAR(c.sidewaysSpeed(), 0.0, 1e-7);
  EXPECT_NEAR(c.velocity.angular, 0.0, 1e-5);
  EXPECT_LT(std::abs(c.last.slip[0]), 1e-4);
  EXPECT_LT(std::abs(c.last.slip[1]), 1e-4);
  // The tyres roll: the wheel's surface speed is the chassis speed.
  EXPECT_NEAR(c.wheels[0].spin * 0.05, c.forwardSpeed(), 1e-4);
  // The encoders saw the distance travelled: wheel angle * r = distance, to a millimetre.
  EXPECT_NEAR(c.wheels[0].angle * 0.05, c.position.x(), 1e-3);
}

TEST(DriveTrain, ServoHoldsSetPointAgainstRollingResistance) {
  // drive_train.hpp/.cpp: the servo "holds that speed against any load the torque limit
  // allows". Rolling resistance needs 0.0106 N m of the 0.3 N m available, so in steady
  // state the wheels and the chassis should run at the set point, whatever it is, and a
  // robot with both wheels commanded alike should not turn.
  for (double setPoint : {0.1, 0.3, 0.6}) {
    SCOPED_TRACE(setPoint);
    Chassis c;
    for (int k = 0; k < 300; ++k) c.step(both(setPoint));
    EXPECT_NEAR(c.forwardSpeed(), setPoint, 1e-4);
    EXPECT_NEAR(c.wheels[0].spin * 0.05, setPoint, 1e-4);
    EXPECT_NEAR(c.velocity.angular, 0.0, 1e-9);
  }
}

TEST(DriveTrain, WheelsSlipAndAccelerationIsBoundedByFriction) {
  // Floor mu = 0.05, motor torque 2 N m, command 1 m/s from rest. The tyres can push at
  // most mu * m * g * driveLoadShare = 0.05 * 3.6 * 9.81 * 0.8 = 1.4126 N, so the chassis
  // accelerates at most 0.05 * 9.81 * 0.8 = 0.3924 m/s^2: 0.1962 m/s after 0.5 s.
  RobotTypeDef type = amigoBotType();
  type.motorTorque = 2.0;
  Chassis c(type, 0.05);
  double previous = 0.0;
  for (int k = 1; k <= 50; ++k) {
    c.step(both(1.0));
    const double accel = (c.forwardSpeed() - previous) / kH;
    EXPECT_LE(accel, 0.3924 * (1 + 1e-9)) << k;
    previous = c.forwardSpeed();
  }
  EXPECT_LE(c.forwardSpeed(), 0.1962 + 1e-9);
  EXPECT_GT(c.forwardSpeed(), 0.19);  // the tyres are at their limit, not below it
  // The wheels spun up to the set point and slip against the floor.
  EXPECT_GT(c.wheels[0].spin * 0.05, 0.9);
  EXPECT_GT(c.last.slip[0], 0.5);
  EXPECT_GT(c.last.slip[1], 0.5);
}

TEST(DriveTrain, LateralGripStopsSidewaysSlidingWithoutTurning) {
  // Sliding sideways at 0.3 m/s with wheels at rest. Each tyre can give at most
  // grip * h = 11.3011 * 0.01 = 0.113 N s per step, so one step removes
  // 2 * 0.113 / 3.6 = 0.0628 m/s: 0.3 -> 0.2372 m/s. Five steps clear it.
  Chassis c;
  c.velocity.linear = Vec2(0.0, 0.3);
  c.step(both(0.0));
  EXPECT_NEAR(c.sidewaysSpeed(), 0.3 - 2 * 0.8 * 14.1264 * kH / 3.6, 1e-9);
  for (int k = 0; k < 9; ++k) c.step(both(0.0));
  EXPECT_LT(std::abs(c.sidewaysSpeed()), 1e-6);
  EXPECT_LT(std::abs(c.forwardSpeed()), 1e-6);
  EXPECT_LT(std::abs(c.heading), 1e-9);
  EXPECT_LT(c.position.y(), 0.3 * 10 * kH);  // it slid less than it would have freely
}

TEST(DriveTrain, LockedWheelMakesTheRobotPivot) {
  // Left wheel locked, right wheel at 0.3 m/s: the robot pivots about its left wheel,
  // turning left at v_right / b (0.3 / 0.26 = 1.15 rad/s), its centre at v_right / 2.
  Chassis c;
  WheelDrive d = both(0.3);
  d.locked = {true, false};
  for (int k = 0; k < 100; ++k) c.step(d);
  const double right = c.wheels[1].spin * 0.05;  // tyre speed, rolling without slip
  EXPECT_NEAR(right, 0.3, 0.01);
  EXPECT_NEAR(c.velocity.angular, right / 0.26, 1e-3);
  EXPECT_NEAR(c.forwardSpeed(), right / 2, 1e-3);
  EXPECT_GT(c.heading, 1.0);  // about 1.1 rad after 1 s
  EXPECT_EQ(c.wheels[0].spin, 0.0);
  EXPECT_EQ(c.wheels[0].angle, 0.0);
  // The locked wheel's contact point stays put: the pivot. Its velocity is v - w * b/2.
  EXPECT_NEAR(c.forwardSpeed() - c.velocity.angular * 0.13, 0.0, 1e-3);
}

TEST(DriveTrain, BothWheelsLockedStopTheRobotWithinFriction) {
  // From 0.5 m/s with both wheels locked: braking is bounded by mu g share = 6.278 m/s^2,
  // so the robot stops in 0.5 / 6.278 = 0.08 s, not at once.
  Chassis c;
  c.velocity.linear = Vec2(0.5, 0.0);
  WheelDrive d = both(0.3);
  d.locked = {true, true};
  c.step(d);
  EXPECT_NEAR(c.forwardSpeed(), 0.5 - 0.8 * 9.81 * 0.8 * kH, 1e-9);
  for (int k = 0; k < 19; ++k) c.step(d);
  EXPECT_LT(std::abs(c.forwardSpeed()), 1e-9);
  EXPECT_LT(c.position.x(), 0.5 * 0.5 / (0.8 * 9.81 * 0.8) + 0.5 * kH);
}

TEST(DriveTrain, HalfEffectiveActuatorsGiveHalfTheSpeed) {
  // Gain 0.5 on both wheels: the servo aims at half the set point (and has half the torque).
  Chassis full, half, reference;
  WheelDrive d = both(0.4);
  d.gain = {0.5, 0.5};
  for (int k = 0; k < 300; ++k) {
    full.step(both(0.4));
    half.step(d);
    reference.step(both(0.2));
  }
  EXPECT_NEAR(half.forwardSpeed(), reference.forwardSpeed(), 1e-6);
  // Half (within the servo's steady-state shortfall, see ServoHoldsSetPoint...).
  EXPECT_NEAR(half.forwardSpeed() / full.forwardSpeed(), 0.5, 0.01);
  // Half on one side only turns the robot toward it.
  Chassis oneSided;
  WheelDrive left = both(0.4);
  left.gain = {0.5, 1.0};
  for (int k = 0; k < 100; ++k) oneSided.step(left);
  EXPECT_NEAR(oneSided.velocity.angular, (0.4 - 0.2) / 0.26, 0.02);
  EXPECT_NEAR(oneSided.wheels[0].spin / oneSided.wheels[1].spin, 0.5, 0.02);
}

TEST(DriveTrain, SimulationRobotCannotOutrunItsTopSpeedScale) {
  // One leader tracking a line at 0.8 m/s with its top speed scaled to 0.5: its wheels
  // saturate at 0.5 m/s and it falls behind at about that speed.
  SimulationDef def;
  def.duration = 6.0;
  def.pose = PoseSource::kTruth;
  def.trajectory.kind = TrajectoryKind::kLine;
  def.trajectory.speed = 0.8;
  RobotDef r;
  r.id = 7;
  r.role = Role::kLeader;
  r.startPose = Eigen::Vector3d(-0.15, 0.0, 0.0);
  def.robots.push_back(r);
  def.estimationGraph = Digraph(1);
  def.controlGraph = Digraph(1);
  Simulation sim(def);
  sim.seams().robots[0].topSpeedScale = 0.5;
  double xAt3 = 0.0;
  while (sim.advance()) {
    const RobotRecord& rec = sim.lastRecord().robots[0];
    for (double w : rec.wheelSpeed) EXPECT_LE(std::abs(w), 0.5 + 1e-6);
    if (sim.lastRecord().sample == 60) xAt3 = rec.pose.x();
  }
  const RobotRecord& rec = sim.lastRecord().robots[0];
  const double speed = (rec.pose.x() - xAt3) / (sim.lastRecord().t - 3.0);
  EXPECT_NEAR(speed, 0.5, 0.01);
  EXPECT_GT(rec.trackingError, 1.0);  // 0.3 m/s short for 6 s
}

TEST(DriveTrain, SimulationStuckWheelSeamLocksTheWheel) {
  // A leader tracking a 0.2 m/s line; at 2 s its left wheel locks. From then on the left
  // wheel reads zero speed and the robot can no longer follow: it swings round its left
  // wheel and the tracking error grows well past what it was while tracking.
  SimulationDef def;
  def.duration = 5.0;
  def.pose = PoseSource::kTruth;
  def.trajectory.kind = TrajectoryKind::kLine;
  def.trajectory.speed = 0.2;
  RobotDef r;
  r.role = Role::kLeader;
  r.startPose = Eigen::Vector3d(-0.15, 0.0, 0.0);
  def.robots.push_back(r);
  def.estimationGraph = Digraph(1);
  def.controlGraph = Digraph(1);
  Simulation sim(def);
  double trackingBefore = 0.0;
  while (sim.advance()) {
    const SampleRecord& rec = sim.lastRecord();
    if (rec.sample == 39) {
      trackingBefore = rec.robots[0].trackingError;
      sim.seams().robots[0].wheelStuck = {true, false};
    }
    if (rec.sample > 40) {
      EXPECT_EQ(rec.robots[0].wheelSpeed[0], 0.0);
    }
  }
  const RobotRecord& rec = sim.lastRecord().robots[0];
  EXPECT_LT(trackingBefore, 0.02);
  EXPECT_GT(rec.trackingError, 0.2);
  EXPECT_GT(std::abs(rec.pose.z()), 0.5);  // it turned
}

TEST(DriveTrain, SimulationRobotCreepsAtAFrozenSlowSetPoint) {
  // A leader on its slot, xi_d a line at 5 mm/s: at sample 0 the command is exactly
  // u = xidot_d = (0.005, 0), so both wheels are set to 5 mm/s; then the robot is frozen
  // (its wheels keep those set points). A robot whose wheels run at 5 mm/s for 10 s goes
  // 5 cm. Two things stop it here: the servo's steady-state shortfall (6.2 mm/s, see
  // ServoHoldsSetPointAgainstRollingResistance) leaves it standing, and once that is fixed,
  // Box2D puts a body slower than its sleep tolerance (1 cm/s) to sleep every 0.5 s,
  // zeroing its velocity (4.5 cm instead of 5).
  SimulationDef def;
  def.duration = 10.0;
  def.pose = PoseSource::kTruth;
  def.trajectory.kind = TrajectoryKind::kLine;
  def.trajectory.speed = 0.005;
  RobotDef r;
  r.role = Role::kLeader;
  r.startPose = Eigen::Vector3d(-0.15, 0.0, 0.0);
  def.robots.push_back(r);
  def.estimationGraph = Digraph(1);
  def.controlGraph = Digraph(1);
  Simulation sim(def);
  sim.advance();
  // (to the float rounding of Box2D's pose: -0.15 m is stored as a float)
  EXPECT_NEAR(sim.lastRecord().robots[0].command.x(), 0.005, 1e-7);
  EXPECT_NEAR(sim.lastRecord().robots[0].command.y(), 0.0, 1e-7);
  sim.seams().robots[0].motion = Motion::kFrozen;
  sim.run();
  EXPECT_NEAR(sim.lastRecord().robots[0].pose.x() - (-0.15), 0.05, 0.002);
  EXPECT_NEAR(sim.lastRecord().robots[0].pose.y(), 0.0, 1e-4);
}

namespace {

// A batch of robots unlike each other (two floors unless `oneFloor`, a locked wheel, a
// saturating launch, a sideways slide, a spin), stepped 200 times alone and as one batch:
// the same bits throughout. A batch of one robot type takes its constants once for all
// lanes, a mixed one lane by lane.
void expectBatchMatchesEachAlone(bool oneFloor) {
  SCOPED_TRACE(oneFloor ? "one floor" : "two floors");
  const DriveTrainParams grippy = makeDriveTrainParams(amigoBotType(), 0.8, 9.81, kH);
  const DriveTrainParams icy = oneFloor ? grippy : makeDriveTrainParams(amigoBotType(), 0.1, 9.81, kH);
  std::array<const DriveTrainParams*, kDriveTrainLanes> params{};
  std::array<WheelDrive, kDriveTrainLanes> drive{};
  std::array<std::array<WheelState, 2>, kDriveTrainLanes> alone{}, batched{};
  std::array<ChassisVelocity, kDriveTrainLanes> velocity{};
  for (int l = 0; l < kDriveTrainLanes; ++l) {
    params[l] = l % 2 == 0 || oneFloor ? &grippy : &icy;
    drive[l] = both(std::array<double, 4>{0.3, 0.75, 0.2, -0.4}[l % 4] * (l < 4 ? 1.0 : 0.5));
  }
  drive[2].locked = {true, false};
  drive[6].locked = {false, true};
  drive[3].gain = {0.5, 1.0};
  drive[9].gain = {1.0, 0.3};
  drive[11].locked = {true, true};
  velocity[3].linear = Vec2(0.1, 0.35);  // sliding sideways
  velocity[13].angular = 2.0;
  velocity[1].angular = 0.8;
  velocity[5].angular = -1.5;
  std::vector<int> otherCounts;
  std::vector<std::array<DriveResult, kDriveTrainLanes>> otherResults;
  std::vector<std::array<std::array<WheelState, 2>, kDriveTrainLanes>> otherSpins;
  for (int step = 0; step < 200; ++step) {
    std::array<DriveTrainLane, kDriveTrainLanes> lanes;
    std::array<DriveResult, kDriveTrainLanes> together;
    const double heading = 0.01 * step;
    for (int l = 0; l < kDriveTrainLanes; ++l) {
      lanes[l] = {params[l], std::cos(heading + l), std::sin(heading + l), velocity[l], &batched[l], &drive[l]};
    }
    // The vector path this processor takes (eight lanes with AVX-512, four with AVX2),
    // and each narrower one down to the two lanes every x86-64 has, against it; then each
    // robot solved alone against it.
    // A batch short of full (as a team's last) takes the same paths with lanes unused.
    constexpr int kShort = kDriveTrainLanes - 5;
    for (const LaneWidth width : {LaneWidth::kTwo, LaneWidth::kFour, LaneWidth::kEight}) {
      for (const int count : {kDriveTrainLanes, kShort}) {
        if (width == LaneWidth::kEight && count == kDriveTrainLanes) continue;  // the default, below
        std::array<DriveResult, kDriveTrainLanes> other;
        std::array<std::array<WheelState, 2>, kDriveTrainLanes> otherWheels = batched;
        std::array<DriveTrainLane, kDriveTrainLanes> otherLanes = lanes;
        for (int l = 0; l < kDriveTrainLanes; ++l) otherLanes[l].wheels = &otherWheels[l];
        solveDriveTrains(otherLanes.data(), count, kH, other.data(), width);
        otherCounts.push_back(count);
        otherResults.push_back(other);
        otherSpins.push_back(otherWheels);
      }
    }
    solveDriveTrains(lanes.data(), kDriveTrainLanes, kH, together.data());
    for (std::size_t w = 0; w < otherResults.size(); ++w) {
      for (int l = 0; l < otherCounts[w]; ++l) {
        ASSERT_EQ(otherResults[w][l].linearImpulse, together[l].linearImpulse) << step << " " << l << " width " << w;
        ASSERT_EQ(otherResults[w][l].angularImpulse, together[l].angularImpulse) << step << " " << l << " width " << w;
        ASSERT_EQ(otherSpins[w][l][0].spin, batched[l][0].spin) << step << " " << l << " width " << w;
        ASSERT_EQ(otherSpins[w][l][1].servoTarget, batched[l][1].servoTarget) << step << " " << l << " width " << w;
      }
    }
    otherCounts.clear();
    otherResults.clear();
    otherSpins.clear();
    for (int l = 0; l < kDriveTrainLanes; ++l) {
      const DriveResult one =
          solveDriveTrain(*params[l], std::cos(heading + l), std::sin(heading + l), velocity[l], alone[l], drive[l], kH);
      ASSERT_EQ(one.linearImpulse.x(), together[l].linearImpulse.x()) << step << " " << l;
      ASSERT_EQ(one.linearImpulse.y(), together[l].linearImpulse.y()) << step << " " << l;
      ASSERT_EQ(one.angularImpulse, together[l].angularImpulse) << step << " " << l;
      ASSERT_EQ(one.slip, together[l].slip) << step << " " << l;
      for (int k = 0; k < 2; ++k) {
        ASSERT_EQ(alone[l][k].spin, batched[l][k].spin);
        ASSERT_EQ(alone[l][k].angle, batched[l][k].angle);
        ASSERT_EQ(alone[l][k].servoTarget, batched[l][k].servoTarget);
      }
      velocity[l].linear += params[l]->invMass * one.linearImpulse;
      velocity[l].angular += params[l]->invInertia * one.angularImpulse;
    }
  }
  // The batch did work: the launch on ice slipped, the locked wheel stayed put.
  EXPECT_EQ(batched[2][0].spin, 0.0);
  EXPECT_EQ(batched[6][1].spin, 0.0);
  EXPECT_GT(std::abs(batched[1][0].spin * icy.wheelRadius - velocity[1].linear.norm()), 0.0);
}

}  // namespace

TEST(DriveTrain, BatchedSolveGivesEachRobotItsOwnSolveBitForBit) {
  const LaneWidth widest = widestLanes();
  std::printf("vector path here: %s\n", widest == LaneWidth::kEight  ? "eight lanes (AVX-512)"
                                         : widest == LaneWidth::kFour ? "four lanes (AVX2)"
                                                                      : "two lanes");
  expectBatchMatchesEachAlone(false);
  expectBatchMatchesEachAlone(true);
}
