#pragma once
// The range of every number that reaches Box2D or the controller. Box2D works in 32-bit
// floats and asserts on a non-finite position or a degenerate shape; outside these ranges a
// value is either not physical (a 10 km robot) or not representable once it is a float (a
// start at 1e308 m). The scenario loader checks each against its source line; validate()
// checks them again for definitions built in code. They are wide on purpose: a value inside
// them may still make a run diverge, which the simulation then stops (Simulation::failure).

namespace formsim::engine::limits {

/// A closed range [min, max]; `minExclusive` makes it (min, max].
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool minExclusive = false;
  constexpr bool contains(double v) const {
    return (minExclusive ? v > min : v >= min) && v <= max;  // false for NaN
  }
};

// Where things are. 10 km: a float still resolves 1 mm there, well under a robot's size.
inline constexpr Range kCoordinate{-1e4, 1e4};      ///< m, any x or y in the world
inline constexpr Range kAngle{-1e3, 1e3};           ///< rad, any heading or angle (~160 turns)
inline constexpr Range kRate{-1e3, 1e3};            ///< rad/s, a turn rate

// Robot types: from a 1 cm micro-robot to a 100 m vehicle; Box2D needs a box of area above
// its epsilon (1.2e-7 m^2), which 1 cm x 1 cm clears by three orders of magnitude.
inline constexpr Range kChassisSize{0.01, 100.0};   ///< m, length and width
inline constexpr Range kWheelDiameter{1e-3, 10.0};  ///< m
inline constexpr Range kWheelBase{0.01, 100.0};     ///< m
inline constexpr Range kAxleOffset{-100.0, 100.0};  ///< m
inline constexpr Range kHandOffset{1e-3, 100.0};    ///< m, d (the linearisation divides by it)
inline constexpr Range kMass{1e-3, 1e6};            ///< kg
inline constexpr Range kWheelSpeed{0.0, 100.0, true};     ///< m/s, a robot's top speed
inline constexpr Range kMotorTorque{0.0, 1e6, true};      ///< N m
inline constexpr Range kTimeConstant{0.0, 1e3};           ///< s
inline constexpr Range kWheelInertia{1e-9, 1e3};          ///< kg m^2
inline constexpr Range kCoefficient{0.0, 100.0};          ///< friction, rolling resistance
inline constexpr Range kFraction{0.0, 1.0};               ///< restitution
inline constexpr Range kLoadShare{0.0, 1.0, true};        ///< drive load share
inline constexpr Range kEncoderTicks{1.0, 1e9};           ///< ticks per revolution

// The world.
inline constexpr Range kFriction{0.0, 100.0, true};   ///< tyre-floor mu
inline constexpr Range kGravity{0.0, 1e3, true};      ///< m/s^2
inline constexpr Range kThickness{1e-3, 1e4};         ///< m, walls, obstacle sides and radii
inline constexpr double kMinWallLength = 1e-3;        ///< m, from `from` to `to`

// Time. The physics step's floor keeps the controller period a whole number of steps that
// fits an int, and steps that Box2D's float time still tells apart.
inline constexpr Range kPhysicsStep{1e-6, 0.1};       ///< s, h (the drive train's stability limit)
inline constexpr double kMaxStepsPerSample = 1e6;     ///< T / h
/// Physics steps in one run, duration / h: counts stay exact in a double and an int64
/// (the scenario's [limits] max_steps sets a lower, adjustable limit).
inline constexpr double kMaxSteps = 1e12;

// Gains and speeds of the scheme: above these a single sample overflows.
inline constexpr Range kGain{0.0, 1e6, true};         ///< 1/s: alpha, gamma, k_ij
inline constexpr Range kSpeed{0.0, 1e3};              ///< m/s, the reference's speed
inline constexpr Range kLength{1e-3, 1e6};            ///< m, a path's radius, width, height
inline constexpr Range kPeriod{1e-3, 1e9};            ///< s, a figure eight's lap
// Any moment or span of a run (a fault's start and length, a hold, an expectation's window):
// about 32 years, so that a time in samples stays far inside an int64 at any period.
inline constexpr Range kTime{0.0, 1e9};               ///< s

// The safety layer ([control.safety]).
inline constexpr Range kSafetyRadius{0.0, 100.0};     ///< m, a safety disc (0: the chassis's own)
inline constexpr Range kSensingRange{0.0, 1e4, true}; ///< m, how far a robot senses
// The execution model (execution_def.hpp). Parameters are checked against these, and
// draws from unbounded distributions are clamped to them, so no draw stops a clock,
// runs it backwards or delays a message forever.
inline constexpr Range kClockOffset{-1e4, 1e4};       ///< s, a clock's error (about 3 hours)
inline constexpr Range kClockSkewPpm{-1e4, 1e4};      ///< ppm (1 %, far beyond any crystal)
inline constexpr Range kClockJitter{0.0, 10.0};       ///< s, a sample's lateness or overrun
inline constexpr Range kMessageLatency{0.0, 1e3};     ///< s
inline constexpr Range kProbability{0.0, 1.0};        ///< loss, overrun
inline constexpr Range kDiameterError{-0.5, 0.5};     ///< fraction of the wheel diameter
inline constexpr Range kCommandLatency{0.0, 10.0};    ///< s, controller to motors
inline constexpr Range kAcceleration{0.0, 1e3};       ///< m/s^2 at the tyre
inline constexpr Range kLogSigma{0.0, 5.0};           ///< a lognormal's sigma

// How a run uses the machine: more threads than this only wait on each other.
inline constexpr Range kThreads{1.0, 256.0};          ///< threads of the robot stack

}  // namespace formsim::engine::limits
