#include <formsim/engine/physical_limits.hpp>
#include <formsim/engine/simulation_def.hpp>
#include <formsim/engine/scheme.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace formsim::engine {

const char* roleName(Role role) {
  switch (role) {
    case Role::kLeader: return "leader";
    case Role::kIntelligent: return "intelligent";
    case Role::kSimple: return "simple";
  }
  return "?";
}

std::int64_t SimulationDef::totalSamples() const { return sampleAt(duration); }

std::int64_t SimulationDef::sampleAt(double seconds) const { return samplesIn(seconds, controllerPeriod()); }

std::int64_t samplesIn(double seconds, double period) {
  // Rounded in double first: a time past 9.2e18 samples must not wrap to a negative count.
  const double samples = std::round(seconds / period);
  if (!(samples >= 0.0)) return 0;
  return samples < static_cast<double>(kNeverSample) ? static_cast<std::int64_t>(samples) : kNeverSample;
}

namespace {

using limits::Range;

bool inRange(const Range& range, double value) { return range.contains(value); }

std::string rangeText(const Range& range) {
  std::ostringstream text;
  text << (range.minExclusive ? "(" : "[") << range.min << ", " << range.max << "]";
  return text.str();
}

// The numbers that reach Box2D or the drive train, for one robot.
void validateRobot(const RobotDef& robot, std::vector<std::string>& problems) {
  std::ostringstream who;
  who << "robot " << robot.id << ": ";
  auto check = [&](const Range& range, double value, const char* what) {
    if (!inRange(range, value)) problems.push_back(who.str() + what + " must be in " + rangeText(range));
  };
  check(limits::kCoordinate, robot.startPose.x(), "start x");
  check(limits::kCoordinate, robot.startPose.y(), "start y");
  check(limits::kAngle, robot.startPose.z(), "start heading");
  check(limits::kCoordinate, robot.offset.x(), "offset x");
  check(limits::kCoordinate, robot.offset.y(), "offset y");
  for (int k = 0; k < 2; ++k) check(limits::kCoordinate, robot.initialEstimate[k], "initial estimate");
  check(limits::kAngle, robot.initialEstimate.z(), "initial estimate theta");
  check(limits::kGain, robot.alpha, "alpha");
  const RobotTypeDef& t = robot.type;
  check(limits::kChassisSize, t.length, "chassis length");
  check(limits::kChassisSize, t.width, "chassis width");
  check(limits::kMass, t.mass, "mass");
  check(limits::kWheelDiameter, t.wheelDiameter, "wheel diameter");
  check(limits::kWheelBase, t.wheelBase, "wheel base");
  check(limits::kAxleOffset, t.axleOffset, "axle offset");
  check(limits::kWheelSpeed, t.maxWheelSpeed, "max wheel speed");
  check(limits::kMotorTorque, t.motorTorque, "motor torque");
  check(limits::kTimeConstant, t.motorTimeConstant, "motor time constant");
  check(limits::kWheelInertia, t.wheelInertia, "wheel inertia");
  check(limits::kLoadShare, t.driveLoadShare, "drive load share");
  check(limits::kCoefficient, t.rollingResistance, "rolling resistance");
  check(limits::kHandOffset, t.handOffset, "hand offset d");
  check(limits::kEncoderTicks, t.encoderTicksPerRev, "encoder resolution");
  check(limits::kCoefficient, t.bodyFriction, "body friction");
  check(limits::kFraction, t.bodyRestitution, "body restitution");
}

void validateWorld(const WorldDef& world, std::vector<std::string>& problems) {
  auto check = [&](const Range& range, double value, const std::string& what) {
    if (!inRange(range, value)) problems.push_back("world: " + what + " must be in " + rangeText(range));
  };
  for (const Vec2& corner : {world.boundsMin, world.boundsMax}) {
    check(limits::kCoordinate, corner.x(), "bounds x");
    check(limits::kCoordinate, corner.y(), "bounds y");
  }
  check(limits::kFriction, world.floorFriction, "floor friction");
  check(limits::kGravity, world.gravity, "gravity");
  for (const WallDef& wall : world.walls) {
    for (const Vec2& end : {wall.from, wall.to}) {
      check(limits::kCoordinate, end.x(), "wall end x");
      check(limits::kCoordinate, end.y(), "wall end y");
    }
    check(limits::kThickness, wall.thickness, "wall thickness");
    if (!((wall.to - wall.from).norm() >= limits::kMinWallLength)) problems.push_back("world: a wall is too short");
  }
  for (const ObstacleDef& obstacle : world.obstacles) {
    check(limits::kCoordinate, obstacle.centre.x(), "obstacle centre x");
    check(limits::kCoordinate, obstacle.centre.y(), "obstacle centre y");
    check(limits::kAngle, obstacle.angle, "obstacle angle");
    if (obstacle.shape == ObstacleShape::kBox) {
      check(limits::kThickness, obstacle.size.x(), "obstacle size");
      check(limits::kThickness, obstacle.size.y(), "obstacle size");
    } else {
      check(limits::kThickness, obstacle.radius, "obstacle radius");
    }
  }
}

}  // namespace

std::vector<std::string> validate(const SimulationDef& def) {
  std::vector<std::string> problems;
  auto require = [&problems](bool ok, const std::string& message) {
    if (!ok) problems.push_back(message);
  };
  if (def.scheme) {
    const MessageLayout layout = def.scheme->layout();
    const auto fits = [](int size) { return size >= 0 && size <= kMaxSchemeMessage; };
    require(fits(layout.estimationSize) && fits(layout.controlSize) && def.scheme->stateSize() >= 0 &&
                def.scheme->stateSize() <= kMaxSchemeState,
            "scheme " + def.schemeName + ": messages of 0 to " + std::to_string(kMaxSchemeMessage) +
                " doubles and a state of 0 to " + std::to_string(kMaxSchemeState) + " are allowed");
    for (const std::string& column : def.scheme->columns()) {
      const bool named = !column.empty() && std::all_of(column.begin(), column.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
      });
      require(named, "scheme " + def.schemeName + ": a column name is lower case letters, digits and _, got \"" +
                         column + "\"");
    }
    require(layout.estimateField < 0 || layout.estimateField + 3 <= layout.size(layout.estimateGraph),
            "scheme " + def.schemeName + ": its estimate field lies outside its message");
    // Robots on their own clocks deliver messages in continuous time, which carries the
    // paper's messages only so far.
    require(!def.execution.onRobotClocks(),
            "scheme " + def.schemeName + " runs on the lock-step sample only: [execution] robot clocks are for the "
            "default scheme, sorensen_ren");
  }
  require(def.duration > 0.0 && def.duration / def.physicsStep <= limits::kMaxSteps,
          "duration must be > 0 s and at most " + std::to_string(static_cast<long long>(limits::kMaxSteps)) +
              " physics steps");
  require(inRange(limits::kPhysicsStep, def.physicsStep), "physics step must be in " + rangeText(limits::kPhysicsStep) + " s");
  require(def.stepsPerSample >= 1 && def.stepsPerSample <= limits::kMaxStepsPerSample,
          "the controller period must be between 1 and 1000000 physics steps");
  require(inRange(limits::kGain, def.gamma), "gamma must be in " + rangeText(limits::kGain));
  require(def.maxFormationPairs >= 1, "max_formation_pairs must be >= 1");
  require(def.messageHistory >= 1, "message history must be >= 1 sample");
  require(inRange(limits::kThreads, def.threads), "threads must be in " + rangeText(limits::kThreads));
  require(!def.robots.empty(), "the team has no robots");
  const int n = static_cast<int>(def.robots.size());
  require(def.estimationGraph.nodeCount() == n, "the estimation graph does not match the team size");
  require(def.controlGraph.nodeCount() == n, "the control graph does not match the team size");
  validateWorld(def.world, problems);
  require(inRange(limits::kSafetyRadius, def.safety.radius), "safety radius must be in " + rangeText(limits::kSafetyRadius) + " m");
  require(inRange(limits::kGain, def.safety.kappa), "safety kappa must be in " + rangeText(limits::kGain));
  require(inRange(limits::kSensingRange, def.safety.range), "safety range must be in " + rangeText(limits::kSensingRange) + " m");
  validateExecution(def.execution, problems);
  std::set<int> ids;
  for (const RobotDef& robot : def.robots) {
    require(ids.insert(robot.id).second, "robot " + std::to_string(robot.id) + ": duplicate id");
    validateRobot(robot, problems);
  }
  for (const Edge& e : def.controlGraph.edges()) {
    if (!inRange(limits::kGain, e.weight)) {
      problems.push_back("control edge weights k_ij must be in " + rangeText(limits::kGain));
      break;
    }
  }
  return problems;
}

}  // namespace formsim::engine
