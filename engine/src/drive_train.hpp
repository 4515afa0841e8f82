#pragma once
// The two driven wheels of a differential-drive chassis as force points on one rigid
// body: speed-servo motors with a torque limit, tyres whose grip is bounded by friction
// times normal load (so they slip), a lateral force that resists sideways sliding, and
// rolling resistance. Solved as velocity constraints with bounded impulses (sequential
// impulses, as Box2D solves contacts), which stays stable for stiff tyres at any step.

#include <formsim/engine/formation_state.hpp>
#include <formsim/engine/robot_type.hpp>

#include <array>

namespace formsim::engine {

/// Constants of one robot type on one floor, derived once.
struct DriveTrainParams {
  double invMass = 0.0;          ///< 1/kg, chassis
  double invInertia = 0.0;       ///< 1/(kg m^2), chassis about its centre
  double wheelRadius = 0.05;     ///< m
  double invWheelInertia = 0.0;  ///< 1/(kg m^2)
  double halfBase = 0.13;        ///< m
  double axleOffset = 0.0;       ///< m ahead of the centre
  double gripLimit = 0.0;        ///< N, mu * normal load per wheel
  double rollingLimit = 0.0;     ///< N m, rolling-resistance torque per wheel
  double torqueLimit = 0.0;      ///< N m per wheel
  double servoBlend = 1.0;       ///< per step, how far the servo's target moves to the set point
  // Effective masses of each tyre's constraints. They do not depend on the heading, since
  // the contact points turn with the chassis: derived once here, not every step.
  std::array<double, 2> rollingMass{0.0, 0.0};        ///< kg, along the tyre, wheel free
  std::array<double, 2> lockedRollingMass{0.0, 0.0};  ///< kg, along the tyre, wheel locked
  std::array<double, 2> sidewaysMass{0.0, 0.0};       ///< kg, across the tyre
};

DriveTrainParams makeDriveTrainParams(const RobotTypeDef& type, double floorFriction,
                                      double gravity, double physicsStep);

/// The chassis as the solver sees it, in world coordinates.
struct ChassisVelocity {
  Vec2 linear{0.0, 0.0};  ///< m/s, of the centre of mass
  double angular = 0.0;   ///< rad/s
};

struct WheelState {
  double spin = 0.0;       ///< rad/s
  double angle = 0.0;      ///< rad, accumulated (what the encoder reads)
  double servoTarget = 0.0;  ///< rad/s, the set point after the servo's first-order response
};

struct WheelDrive {
  std::array<double, 2> setPoint{0.0, 0.0};  ///< m/s at the tyre (left, right)
  std::array<double, 2> gain{1.0, 1.0};      ///< actuator effectiveness
  std::array<bool, 2> locked{false, false};  ///< a stuck or braked wheel
};

struct DriveResult {
  Vec2 linearImpulse{0.0, 0.0};  ///< N s on the centre of mass
  double angularImpulse = 0.0;   ///< N m s
  std::array<double, 2> slip{0.0, 0.0};  ///< m/s, tyre speed minus ground speed, before solving
};

/// One physics step of the drive train. `cosHeading`, `sinHeading` give the chassis
/// orientation. Updates the wheels (spin and angle) and returns the impulses for the
/// chassis, which the caller hands to the rigid-body solver.
DriveResult solveDriveTrain(const DriveTrainParams& params, double cosHeading, double sinHeading,
                            const ChassisVelocity& chassis, std::array<WheelState, 2>& wheels,
                            const WheelDrive& drive, double physicsStep);

/// One robot's part of a batched solve: solveDriveTrain's arguments.
struct DriveTrainLane {
  const DriveTrainParams* params = nullptr;
  double cosHeading = 1.0, sinHeading = 0.0;
  ChassisVelocity chassis;
  std::array<WheelState, 2>* wheels = nullptr;
  const WheelDrive* drive = nullptr;
};

/// Robots solved together by solveDriveTrains.
inline constexpr int kDriveTrainLanes = 16;

/// How many robots one vector instruction serves: eight with AVX-512, four with AVX2, two
/// with SSE2 (every x86-64); a batch fills two registers of one, as often as it takes. All
/// give the same bits; the widest the processor has is the default, and a narrower one
/// is used where it is asked for but the processor has not the wider.
enum class LaneWidth { kTwo, kFour, kEight };
LaneWidth widestLanes();

/// solveDriveTrain for `count` (<= kDriveTrainLanes) robots at once, with the same
/// arithmetic for each, so the same bits. One robot's sweeps are a chain of dependent
/// operations; solving independent robots in the lanes of vector instructions does the
/// work of several in the time of one.
void solveDriveTrains(const DriveTrainLane* lanes, int count, double physicsStep, DriveResult* results,
                      LaneWidth width = widestLanes());

}  // namespace formsim::engine
