#include "core/live_action.hpp"

#include <array>
#include <cassert>
#include <utility>

namespace formsim::play {

namespace {

constexpr std::array<std::pair<ActionKind, std::string_view>, 9> kNames = {{
    {ActionKind::kKill, "kill"},
    {ActionKind::kRestore, "restore"},
    {ActionKind::kMakeLeader, "leader"},
    {ActionKind::kMakeIntelligent, "intelligent"},
    {ActionKind::kMakeSimple, "simple"},
    {ActionKind::kDropLink, "drop"},
    {ActionKind::kRestoreLink, "restore_link"},
    {ActionKind::kHoldReference, "hold"},
    {ActionKind::kReleaseReference, "release"},
}};

}  // namespace

std::string_view actionName(ActionKind kind) {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "?";
}

std::optional<ActionKind> actionFromName(std::string_view name) {
  for (const auto& [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

bool addsFault(ActionKind kind) {
  switch (kind) {
    case ActionKind::kKill:
    case ActionKind::kMakeLeader:
    case ActionKind::kMakeIntelligent:
    case ActionKind::kMakeSimple:
    case ActionKind::kDropLink:
      return true;
    default:
      return false;
  }
}

std::string linkName(const LinkRef& link) {
  return std::to_string(link.fromId) + "->" + std::to_string(link.toId);
}

std::string_view graphName(engine::GraphKind graph) {
  return graph == engine::GraphKind::kEstimation ? "estimation" : "control";
}

faults::FaultDef liveFaultDef(const LiveAction& action, std::string id, double startTime) {
  assert(addsFault(action.kind));
  faults::FaultDef def;
  def.id = std::move(id);
  def.at = faults::TimeSpec{startTime};
  faults::TargetSpec robot;
  robot.kind = faults::TargetSpec::Kind::kRobot;
  robot.robotId = action.robotId;
  switch (action.kind) {
    case ActionKind::kKill:
      def.kind = faults::FaultKind::kRobotLoss;
      def.lossMode = faults::LossMode::kHalt;
      def.targets = {robot};
      break;
    case ActionKind::kMakeLeader:
      def.kind = faults::FaultKind::kLeaderAdd;
      def.targets = {robot};
      break;
    case ActionKind::kMakeIntelligent:
    case ActionKind::kMakeSimple:
      def.kind = faults::FaultKind::kLeaderRemove;
      def.followerKind = action.kind == ActionKind::kMakeSimple ? engine::Role::kSimple
                                                                : engine::Role::kIntelligent;
      def.targets = {robot};
      break;
    case ActionKind::kDropLink: {
      def.kind = faults::FaultKind::kLinkDropout;
      def.dropout = faults::DropoutMode::kWindow;
      def.graph = action.link.graph == engine::GraphKind::kEstimation
                      ? faults::GraphSelection::kEstimation
                      : faults::GraphSelection::kControl;
      faults::TargetSpec edge;
      edge.kind = faults::TargetSpec::Kind::kEdge;
      edge.from = action.link.fromId;
      edge.to = action.link.toId;
      def.targets = {edge};
      break;
    }
    default:
      break;
  }
  return def;
}

std::string roleTitle(engine::Role role) {
  const std::string name = engine::roleName(role);
  return role == engine::Role::kLeader ? name : name + " follower";
}

}  // namespace formsim::play
