#include "drive_train.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace formsim::engine {

namespace {
constexpr int kIterations = 4;  // sequential-impulse sweeps: 4 settle the two coupled wheels

// W values, one per robot of a batch, as a GCC/Clang vector: each operation acts on every
// lane at once and is the same IEEE operation as on one double (there is no fused
// multiply-add on either path), so a lane's bits are those of the robot solved alone.
// (Spelled out per width: GCC does not apply vector_size to a type that depends on a
// template parameter.)
template <int W>
struct Vector;
template <>
struct Vector<2> {
  using Lanes = double __attribute__((vector_size(16)));
  using Mask = std::int64_t __attribute__((vector_size(16)));
};
template <>
struct Vector<4> {
  using Lanes = double __attribute__((vector_size(32)));
  using Mask = std::int64_t __attribute__((vector_size(32)));
};
template <>
struct Vector<8> {
  using Lanes = double __attribute__((vector_size(64)));
  using Mask = std::int64_t __attribute__((vector_size(64)));
};

// Adds the impulse `push` to an accumulated one clamped to [-limit, limit], and leaves in
// `push` what was applied. The selects are std::clamp's comparisons, so NaN and signed
// zeros fare alike. (Results by reference: a 4-lane vector is not returned by value in
// the baseline x86-64 ABI.)
template <typename Lanes>
[[gnu::always_inline]] inline void clampAccumulate(Lanes& accumulated, Lanes& push, const Lanes& limit) {
  const Lanes sum = accumulated + push;
  const Lanes raised = sum < -limit ? -limit : sum;
  const Lanes next = limit < raised ? limit : raised;
  push = next - accumulated;
  accumulated = next;
}

// Whether any lane of a comparison's result is set (all ones).
template <typename Mask>
[[gnu::always_inline]] inline bool anyLane(const Mask& mask) {
  std::int64_t any = 0;
  for (std::size_t l = 0; l < sizeof(Mask) / sizeof(std::int64_t); ++l) any |= mask[l];
  return any != 0;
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
  // Wheel k at (axleOffset, side) in the chassis frame: a push along the tyre turns the
  // chassis with arm `side`, one across it with arm `axleOffset`.
  const double wheelTerm = p.wheelRadius * p.wheelRadius * p.invWheelInertia;
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? p.halfBase : -p.halfBase;
    p.lockedRollingMass[k] = 1.0 / (p.invMass + side * side * p.invInertia);
    p.rollingMass[k] = 1.0 / (wheelTerm + p.invMass + side * side * p.invInertia);
    p.sidewaysMass[k] = 1.0 / (p.invMass + p.axleOffset * p.axleOffset * p.invInertia);
  }
  return p;
}

namespace {

// The sequential-impulse solve of up to W robots, one lane each. Every lane's operations
// are exactly those of one robot solved alone (a select keeps a value's bits, and scaling
// by 1 leaves them as they are), so batching changes no result. Unused lanes repeat the
// first robot and are not written back.
template <int W>
struct LaneSolve {
  using Lanes = typename Vector<W>::Lanes;
  using LaneMask = typename Vector<W>::Mask;
  // The chassis in its own frame (x forward, y to the left), where the contact points are
  // fixed: wheel k sits at (axleOffset, side_k).
  // gather() sets every lane of these (left uninitialised: zeroing them costs as much as a
  // sweep).
  Lanes vx, vy, w, vx0, vy0, w0;
  Lanes cosHeading, sinHeading;
  Lanes invMass, invInertia, radius, invWheelInertia, wheelInertia, axle, grip, grip2, rollingLimit;
  Lanes servoBlend, torqueLimit;
  Lanes spin[2], servo[2], target[2], motorLimit[2], side[2], rollingMass[2], sidewaysMass[2];
  LaneMask turns[2];  // a locked wheel neither resists, nor is driven, nor spins
  Lanes slip[2];
  Lanes motor[2]{}, rolling[2]{}, longitudinal[2]{}, sideways[2]{};  // accumulated impulses

  [[gnu::always_inline]] void gather(const DriveTrainLane* lane, int count, double h) {
    // A batch is most often of one robot type: its constants are then set once for every
    // lane, not lane by lane.
    bool oneType = true;
    for (int l = 1; l < count; ++l) oneType = oneType && lane[l].params == lane[0].params;
    if (oneType) {
      gatherType(*lane[0].params, h, -1);
    } else {
      for (int l = 0; l < W; ++l) gatherType(*lane[l < count ? l : 0].params, h, l);
    }
    Lanes gain[2]{}, setPoint[2]{};
    for (int l = 0; l < W; ++l) {
      const DriveTrainLane& in = lane[l < count ? l : 0];
      const Vec2& v = in.chassis.linear;
      cosHeading[l] = in.cosHeading;
      sinHeading[l] = in.sinHeading;
      vx[l] = in.cosHeading * v.x() + in.sinHeading * v.y();
      vy[l] = -in.sinHeading * v.x() + in.cosHeading * v.y();
      w[l] = in.chassis.angular;
      const DriveTrainParams& p = *in.params;
      const WheelDrive& drive = *in.drive;
      for (int k = 0; k < 2; ++k) {
        const WheelState& wheel = (*in.wheels)[k];
        const bool locked = drive.locked[k];
        gain[k][l] = drive.gain[k];
        setPoint[k][l] = drive.setPoint[k];
        spin[k][l] = locked ? 0.0 : wheel.spin;
        servo[k][l] = locked ? 0.0 : wheel.servoTarget;
        rollingMass[k][l] = locked ? p.lockedRollingMass[k] : p.rollingMass[k];
        turns[k][l] = locked ? 0 : -1;
      }
    }
    for (int k = 0; k < 2; ++k) {
      // The speed servo follows its set point with a first-order response and, like a
      // real motor controller with integral action, holds that speed against any load the
      // torque limit allows.
      const Lanes command = gain[k] * setPoint[k] / radius;
      servo[k] += (command - servo[k]) * servoBlend;
      target[k] = turns[k] ? servo[k] : Lanes{};
      motorLimit[k] = torqueLimit * gain[k] * h;
      slip[k] = spin[k] * radius - (vx - w * side[k]);
    }
    vx0 = vx;
    vy0 = vy;
    w0 = w;
  }

  // The constants of a robot type, into lane l, or into every lane for l = -1.
  [[gnu::always_inline]] void gatherType(const DriveTrainParams& p, double h, int l) {
    const auto set = [l](Lanes& lanes, double value) {
      for (int m = 0; m < W; ++m) {
        if (l < 0 || m == l) lanes[m] = value;
      }
    };
    set(invMass, p.invMass);
    set(invInertia, p.invInertia);
    set(radius, p.wheelRadius);
    set(invWheelInertia, p.invWheelInertia);
    set(wheelInertia, 1.0 / p.invWheelInertia);
    set(axle, p.axleOffset);
    set(grip, p.gripLimit * h);
    set(grip2, (p.gripLimit * h) * (p.gripLimit * h));
    set(rollingLimit, p.rollingLimit * h);
    set(servoBlend, p.servoBlend);
    set(torqueLimit, p.torqueLimit);
    set(side[0], p.halfBase);
    set(side[1], -p.halfBase);
    set(sidewaysMass[0], p.sidewaysMass[0]);
    set(sidewaysMass[1], p.sidewaysMass[1]);
  }

  // One sequential-impulse pass over wheel k's motor and tyre.
  [[gnu::always_inline]] void sweepWheel(int k) {
    // Rolling resistance, a bounded torque against the wheel's turning; then the motor,
    // driving the wheel to its target speed within the torque limit. In this order the tyre
    // sees the speed the motor holds, so there is no steady-state shortfall.
    Lanes resistance = -spin[k] * wheelInertia;
    clampAccumulate(rolling[k], resistance, rollingLimit);
    const Lanes resisted = spin[k] + invWheelInertia * resistance;
    Lanes drive = (target[k] - resisted) * wheelInertia;
    clampAccumulate(motor[k], drive, motorLimit[k]);
    const Lanes driven = resisted + invWheelInertia * drive;
    const Lanes sp = turns[k] ? driven : spin[k];
    // Tyre: remove the rolling slip and the sideways sliding, within the friction circle.
    const Lanes contactX = vx - w * side[k];
    const Lanes contactY = vy + w * axle;
    Lanes nextLong = longitudinal[k] + (sp * radius - contactX) * rollingMass[k];
    Lanes nextSide = sideways[k] - contactY * sidewaysMass[k];
    const Lanes magnitude2 = nextLong * nextLong + nextSide * nextSide;
    const LaneMask sliding = magnitude2 > grip2;
    if (anyLane(sliding)) {  // one test for the batch: a tyre rarely slides
      Lanes scale = Lanes{} + 1.0;
      for (int l = 0; l < W; ++l) {
        if (sliding[l]) scale[l] = grip[l] / std::sqrt(magnitude2[l]);  // roots only where needed
      }
      nextLong *= scale;
      nextSide *= scale;
    }
    const Lanes dLong = nextLong - longitudinal[k];
    const Lanes dSide = nextSide - sideways[k];
    longitudinal[k] = nextLong;
    sideways[k] = nextSide;
    vx += invMass * dLong;
    vy += invMass * dSide;
    w += invInertia * (axle * dSide - side[k] * dLong);
    spin[k] = turns[k] ? sp - radius * dLong * invWheelInertia : sp;
  }

  [[gnu::always_inline]] void scatter(const DriveTrainLane* lane, int count, double h, DriveResult* result) const {
    // Back to the world frame, and from velocity changes to impulses.
    const Lanes dvx = vx - vx0, dvy = vy - vy0;
    const Lanes linearX = (cosHeading * dvx - sinHeading * dvy) / invMass;
    const Lanes linearY = (sinHeading * dvx + cosHeading * dvy) / invMass;
    const Lanes angular = (w - w0) / invInertia;
    for (int l = 0; l < count; ++l) {
      for (int k = 0; k < 2; ++k) {
        WheelState& wheel = (*lane[l].wheels)[k];
        wheel.spin = spin[k][l];
        wheel.angle += wheel.spin * h;
        wheel.servoTarget = servo[k][l];
        result[l].slip[k] = slip[k][l];
      }
      result[l].linearImpulse = Vec2(linearX[l], linearY[l]);
      result[l].angularImpulse = angular[l];
    }
  }
};

// Two register-wide solves side by side: each sweep of one is followed by the same sweep
// of the other, two independent chains the processor overlaps, where one chain alone would
// leave it waiting on each result. 2W lanes; the second set may be empty.
template <int W>
[[gnu::always_inline]] inline void solveLanes(const DriveTrainLane* lane, int count, double h, DriveResult* result) {
  LaneSolve<W> first, second;
  const int firstCount = std::min(W, count), secondCount = count - firstCount;
  first.gather(lane, firstCount, h);
  second.gather(secondCount > 0 ? lane + W : lane, secondCount, h);  // none: repeats, writes nothing
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    for (int k = 0; k < 2; ++k) {
      first.sweepWheel(k);
      second.sweepWheel(k);
    }
  }
  first.scatter(lane, firstCount, h, result);
  if (secondCount > 0) second.scatter(lane + W, secondCount, h, result + W);
}

// Sixteen lanes, two AVX-512 registers, where the processor has AVX-512; eight lanes, two
// AVX registers, where it has AVX2; four lanes, two SSE2 registers, everywhere else. The
// same bits on each: the project compiles with -ffp-contract=off, so the multiply-adds
// AVX-512 brings are never fused.
#if defined(__x86_64__) && defined(__GNUC__)
[[gnu::target("avx512f,avx512dq")]] void solveAvx512Lanes(const DriveTrainLane* lanes, int count, double h,
                                                          DriveResult* results) {
  solveLanes<8>(lanes, count, h, results);
}
[[gnu::target("avx2")]] void solveAvx2Lanes(const DriveTrainLane* lanes, int count, double h, DriveResult* results) {
  for (int first = 0; first < count; first += 8) {
    solveLanes<4>(lanes + first, std::min(8, count - first), h, results + first);
  }
}
LaneWidth supportedLanes() {
  __builtin_cpu_init();  // in case this runs before main, from a static constructor
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) return LaneWidth::kEight;
  return __builtin_cpu_supports("avx2") ? LaneWidth::kFour : LaneWidth::kTwo;
}
#else
void solveAvx512Lanes(const DriveTrainLane*, int, double, DriveResult*) {}
void solveAvx2Lanes(const DriveTrainLane*, int, double, DriveResult*) {}
LaneWidth supportedLanes() { return LaneWidth::kTwo; }
#endif

}  // namespace

DriveResult solveDriveTrain(const DriveTrainParams& params, double cosHeading, double sinHeading,
                            const ChassisVelocity& chassis, std::array<WheelState, 2>& wheels,
                            const WheelDrive& drive, double physicsStep) {
  const DriveTrainLane lane{&params, cosHeading, sinHeading, chassis, &wheels, &drive};
  DriveResult result;
  solveLanes<2>(&lane, 1, physicsStep, &result);
  return result;
}

LaneWidth widestLanes() {
  static const LaneWidth widest = supportedLanes();
  return widest;
}

void solveDriveTrains(const DriveTrainLane* lanes, int count, double physicsStep, DriveResult* results,
                      LaneWidth width) {
  if (count <= 0) return;
  const LaneWidth widest = widestLanes();
  if (width == LaneWidth::kEight && widest == LaneWidth::kEight) {
    return solveAvx512Lanes(lanes, count, physicsStep, results);
  }
  if (width != LaneWidth::kTwo && widest != LaneWidth::kTwo) {
    return solveAvx2Lanes(lanes, count, physicsStep, results);
  }
  for (int first = 0; first < count; first += 4) {
    solveLanes<2>(lanes + first, std::min(4, count - first), physicsStep, results + first);
  }
}

}  // namespace formsim::engine
