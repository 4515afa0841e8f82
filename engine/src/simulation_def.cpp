#include <formsim/engine/simulation_def.hpp>

#include <cmath>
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

std::int64_t SimulationDef::totalSamples() const {
  return static_cast<std::int64_t>(std::llround(duration / controllerPeriod()));
}

std::vector<std::string> validate(const SimulationDef& def) {
  std::vector<std::string> problems;
  auto require = [&problems](bool ok, const std::string& message) {
    if (!ok) problems.push_back(message);
  };
  require(def.duration > 0.0, "duration must be > 0 s");
  require(def.physicsStep > 0.0 && def.physicsStep <= 0.1, "physics step must be in (0, 0.1] s");
  require(def.stepsPerSample >= 1, "the controller period must be at least one physics step");
  require(def.gamma > 0.0, "gamma must be > 0");
  require(def.maxFormationPairs >= 1, "max_formation_pairs must be >= 1");
  require(def.messageHistory >= 1, "message history must be >= 1 sample");
  require(!def.robots.empty(), "the team has no robots");
  const int n = static_cast<int>(def.robots.size());
  require(def.estimationGraph.nodeCount() == n, "the estimation graph does not match the team size");
  require(def.controlGraph.nodeCount() == n, "the control graph does not match the team size");
  std::set<int> ids;
  for (const RobotDef& robot : def.robots) {
    std::ostringstream who;
    who << "robot " << robot.id << ": ";
    require(ids.insert(robot.id).second, who.str() + "duplicate id");
    const RobotTypeDef& t = robot.type;
    require(t.length > 0 && t.width > 0, who.str() + "chassis size must be > 0");
    require(t.mass > 0, who.str() + "mass must be > 0");
    require(t.wheelDiameter > 0 && t.wheelBase > 0, who.str() + "wheel sizes must be > 0");
    require(t.maxWheelSpeed > 0 && t.motorTorque > 0, who.str() + "motor limits must be > 0");
    require(t.motorTimeConstant >= 0, who.str() + "motor time constant must be >= 0");
    require(t.wheelInertia > 0, who.str() + "wheel inertia must be > 0");
    require(t.driveLoadShare > 0 && t.driveLoadShare <= 1, who.str() + "drive load share must be in (0, 1]");
    require(t.handOffset > 0, who.str() + "hand offset d must be > 0");
    require(t.encoderTicksPerRev >= 1, who.str() + "encoder resolution must be >= 1 tick");
    require(robot.alpha > 0, who.str() + "alpha must be > 0");
  }
  for (const Edge& e : def.controlGraph.edges()) {
    if (!(e.weight > 0)) {
      problems.push_back("control edge weights k_ij must be > 0");
      break;
    }
  }
  return problems;
}

}  // namespace formsim::engine
