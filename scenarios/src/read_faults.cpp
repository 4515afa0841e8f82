// Reader of [[faults]]: one table per fault, with the keys its kind takes. A key that
// belongs to another kind is reported as such, so that a fault copied and edited from
// another kind says what is left over.
#include "fault_readers.hpp"

#include <formsim/engine/metrics.hpp>
#include <formsim/scenarios/topology.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace formsim::scenarios {

namespace {

using faults::FaultDef;
using faults::FaultKind;
using faults::TargetSpec;

// The keys each kind takes beyond the common ones (id, kind, at, duration, targets).
const std::map<FaultKind, std::vector<std::string_view>>& kindKeys() {
  static const std::map<FaultKind, std::vector<std::string_view>> keys{
      {FaultKind::kRobotLoss, {"mode"}},
      {FaultKind::kLinkDropout, {"graph", "mode", "probability", "p_fail", "p_recover", "symmetric"}},
      {FaultKind::kPartition, {"graph", "groups"}},
      {FaultKind::kLeaderSwitch, {"from", "to", "follower_kind"}},
      {FaultKind::kLeaderAdd, {}},
      {FaultKind::kLeaderRemove, {"follower_kind"}},
      {FaultKind::kCommDelay, {"graph", "delay", "jitter", "reorder", "symmetric"}},
      {FaultKind::kByzantineLeader, {"mode", "value"}},
      {FaultKind::kSensor, {"bias", "drift", "noise", "stuck"}},
      {FaultKind::kActuator, {"wheel", "stuck", "gain", "top_speed"}},
      {FaultKind::kRobotJoin, {}},
  };
  return keys;
}

bool targetsLinks(FaultKind kind) { return kind == FaultKind::kLinkDropout || kind == FaultKind::kCommDelay; }
bool takesTargets(FaultKind kind) {
  return kind != FaultKind::kPartition && kind != FaultKind::kLeaderSwitch;
}

class FaultReader {
 public:
  FaultReader(TableReader& table, const TeamIndex& team, const engine::SimulationDef& sim)
      : table_(table), sink_(table.sink()), team_(team), sim_(sim) {}

  FaultDef read(FaultKind kind) {
    FaultDef f;
    f.kind = kind;
    f.sourceLine = static_cast<int>(table_.where().begin.line);
    readTime("at", f.at, /*required=*/true);
    if (table_.has("duration")) {
      faults::TimeSpec duration;
      if (readTime("duration", duration, false)) f.duration = duration;
    }
    if (takesTargets(kind)) readTargets(f);
    switch (kind) {
      case FaultKind::kRobotLoss:
        table_.choice("mode", f.lossMode,
                      {{"halt", faults::LossMode::kHalt}, {"silent", faults::LossMode::kSilent},
                       {"frozen", faults::LossMode::kFrozen}});
        break;
      case FaultKind::kLinkDropout:
        readGraphSelection(f);
        table_.choice("mode", f.dropout,
                      {{"window", faults::DropoutMode::kWindow}, {"bernoulli", faults::DropoutMode::kBernoulli},
                       {"gilbert_elliott", faults::DropoutMode::kGilbertElliott}});
        table_.number("probability", f.probability, kProbability);
        table_.number("p_fail", f.pFail, kProbability);
        table_.number("p_recover", f.pRecover, kProbability);
        table_.boolean("symmetric", f.symmetric);
        break;
      case FaultKind::kPartition:
        readGraphSelection(f);
        readGroups(f);
        break;
      case FaultKind::kLeaderSwitch:
        readRobotKey("from", f.fromRobot);
        readRobotKey("to", f.toRobot);
        readFollowerKind(f);
        if (f.fromRobot != 0 && f.fromRobot == f.toRobot)
          sink_.error(table_.get("to")->source(), table_.pathOf("to"), "leadership must move to another robot");
        break;
      case FaultKind::kLeaderRemove:
        readFollowerKind(f);
        break;
      case FaultKind::kCommDelay: {
        readGraphSelection(f);
        table_.number("delay", f.delay, kNonNegative);
        table_.number("jitter", f.jitter, kNonNegative);
        table_.boolean("reorder", f.reorder);
        table_.boolean("symmetric", f.symmetric);
        const double samples = (f.delay + f.jitter) / sim_.controllerPeriod();
        if (samples > kMaxDelaySamples) {
          sink_.error(table_.where(), table_.pathOf("delay"),
                      "delay + jitter is " + formatNumber(samples) + " controller samples; at most " +
                          std::to_string(kMaxDelaySamples) + " are kept");
        }
        break;
      }
      case FaultKind::kByzantineLeader:
        table_.choice("mode", f.signal,
                      {{"bias", faults::SignalMode::kBias}, {"ramp", faults::SignalMode::kRamp},
                       {"noise", faults::SignalMode::kNoise}});
        if (table_.require("value")) table_.vec3("value", f.value, "[x, y, theta]");
        break;
      case FaultKind::kSensor: {
        const bool any = table_.has("bias") || table_.has("drift") || table_.has("noise") || table_.has("stuck");
        table_.vec3("bias", f.bias, "[x, y, theta]");
        table_.vec3("drift", f.drift, "[x, y, theta]");
        if (table_.vec3("noise", f.noise, "[x, y, theta]") && f.noise.minCoeff() < 0)
          sink_.error(table_.get("noise")->source(), table_.pathOf("noise"), "standard deviations must be >= 0");
        table_.boolean("stuck", f.stuck);
        if (!any) sink_.error(table_.where(), table_.path(), "a sensor fault needs bias, drift, noise or stuck");
        break;
      }
      case FaultKind::kActuator: {
        const bool any = table_.has("stuck") || table_.has("gain") || table_.has("top_speed");
        table_.choice("wheel", f.wheel,
                      {{"left", faults::WheelSelection::kLeft}, {"right", faults::WheelSelection::kRight},
                       {"both", faults::WheelSelection::kBoth}});
        table_.boolean("stuck", f.wheelStuck);
        table_.number("gain", f.gain, kFraction);
        table_.number("top_speed", f.topSpeed, kFraction);
        if (!any) sink_.error(table_.where(), table_.path(), "an actuator fault needs stuck, gain or top_speed");
        break;
      }
      case FaultKind::kRobotJoin:
        for (const TargetSpec& t : f.targets) {
          if (t.kind != TargetSpec::Kind::kRobot) continue;
          const auto index = team_.index(t.robotId);
          if (index && sim_.robots[*index].active)
            sink_.error(table_.get("targets")->source(), table_.pathOf("targets"),
                        "robot " + std::to_string(t.robotId) + " is active from the start; a joining robot needs `active = false`");
        }
        if (f.targets.empty()) sink_.error(table_.where(), table_.path(), "robot_join needs `targets`: the robots that join");
        break;
      case FaultKind::kLeaderAdd:
        break;
    }
    return f;
  }

 private:
  static constexpr int kMaxDelaySamples = 1000;
  inline static const Bounds kProbability{.atLeast = 0.0, .atMost = 1.0};
  inline static const Bounds kFraction{.above = 0.0, .atMost = 1.0};

  bool readTime(std::string_view key, faults::TimeSpec& out, bool required) {
    if (required && !table_.require(key)) return false;
    const toml::node* node = table_.get(key);
    if (!node) return false;
    const std::string path = table_.pathOf(key);
    const Bounds bounds = key == "duration" ? kPositive : kNonNegative;
    if (const toml::table* range = node->as_table()) {
      TableReader reader(range, path, sink_);
      bool ok = false;
      if (reader.require("uniform")) {
        if (auto pair = readNumberTuple(*reader.get("uniform"), reader.pathOf("uniform"), sink_, 2, "[low, high]")) {
          const double low = (*pair)[0], high = (*pair)[1];
          const std::string problem = checkBounds(low, bounds);
          if (!problem.empty() || high < low) {
            sink_.error(reader.get("uniform")->source(), reader.pathOf("uniform"),
                        !problem.empty() ? problem : "expected low <= high");
          } else {
            out = {low, true, low, high};
            ok = true;
          }
        }
      }
      reader.finish();
      return ok;
    }
    if (!node->is_number()) {
      sink_.error(node->source(), path, "expected seconds (a number) or { uniform = [low, high] }, got " + describeNode(*node));
      return false;
    }
    const auto value = readNumber(*node, path, sink_, bounds);
    if (value) out = {*value, false, 0.0, 0.0};
    return value.has_value();
  }

  void readGraphSelection(FaultDef& f) {
    table_.choice("graph", f.graph,
                  {{"estimation", faults::GraphSelection::kEstimation}, {"control", faults::GraphSelection::kControl},
                   {"both", faults::GraphSelection::kBoth}});
  }

  void readFollowerKind(FaultDef& f) {
    table_.choice("follower_kind", f.followerKind,
                  {{"intelligent", engine::Role::kIntelligent}, {"simple", engine::Role::kSimple}});
  }

  void readRobotKey(std::string_view key, int& out) {
    if (!table_.require(key)) return;
    int id = 0;
    if (!table_.integer(key, id)) return;
    if (!team_.index(id)) {
      sink_.error(table_.get(key)->source(), table_.pathOf(key),
                  "unknown robot id " + std::to_string(id) + " (robots are " + team_.describeIds() + ")");
      return;
    }
    out = id;
  }

  bool edgeExists(const EdgeSpec& e, faults::GraphSelection graph) const {
    const int from = *team_.index(e.from), to = *team_.index(e.to);
    const bool inEstimation = sim_.estimationGraph.hasEdge(from, to);
    const bool inControl = sim_.controlGraph.hasEdge(from, to);
    switch (graph) {
      case faults::GraphSelection::kEstimation: return inEstimation;
      case faults::GraphSelection::kControl: return inControl;
      case faults::GraphSelection::kBoth: return inEstimation || inControl;
    }
    return false;
  }

  void readTargets(FaultDef& f) {
    const toml::array* list = table_.array("targets");
    if (!list) return;
    // The graph selection decides which edges must exist; read it first.
    if (targetsLinks(f.kind)) readGraphSelection(f);
    const std::string listPath = table_.pathOf("targets");
    const int teamSize = static_cast<int>(team_.ids.size());
    for (std::size_t i = 0; i < list->size(); ++i) {
      const toml::node& node = *list->get(i);
      const std::string path = indexPath(listPath, i);
      auto unknownRobot = [&](int id) {
        sink_.error(node.source(), path, "unknown robot id " + std::to_string(id) + " (robots are " + team_.describeIds() + ")");
      };
      if (const auto* integer = node.as_integer()) {
        const int id = static_cast<int>(integer->get());
        if (!team_.index(id)) {
          unknownRobot(id);
          continue;
        }
        f.targets.push_back({TargetSpec::Kind::kRobot, id});
        continue;
      }
      const auto* text = node.as_string();
      if (!text) {
        sink_.error(node.source(), path, "expected a robot id or a selector string, got " + describeNode(node));
        continue;
      }
      const std::string s = text->get();
      TargetSpec t;
      if (s == "leaders") {
        t.kind = TargetSpec::Kind::kLeaders;
      } else if (s == "followers") {
        t.kind = TargetSpec::Kind::kFollowers;
      } else if (s == "all") {
        t.kind = TargetSpec::Kind::kAll;
      } else if (s.rfind("random:", 0) == 0) {
        t.kind = TargetSpec::Kind::kRandom;
        try {
          t.count = std::stoi(s.substr(7));
        } catch (...) {
          t.count = 0;
        }
        if (t.count < 1 || t.count > teamSize) {
          sink_.error(node.source(), path, "expected \"random:N\" with N in 1.." + std::to_string(teamSize) + ", got \"" + s + "\"");
          continue;
        }
      } else if (s.rfind("robot:", 0) == 0) {
        t.kind = TargetSpec::Kind::kRobotLinks;
        int id = 0;
        try {
          id = std::stoi(s.substr(6));
        } catch (...) {
          sink_.error(node.source(), path, "expected \"robot:N\" with a robot id, got \"" + s + "\"");
          continue;
        }
        if (!team_.index(id)) {
          unknownRobot(id);
          continue;
        }
        t.robotId = id;
      } else if (auto edge = parseEdgeSpec(s)) {
        if (!targetsLinks(f.kind)) {
          sink_.error(node.source(), path, "an edge targets links, but " + std::string(faults::faultKindName(f.kind)) + " acts on robots");
          continue;
        }
        if (!team_.index(edge->from) || !team_.index(edge->to)) {
          unknownRobot(team_.index(edge->from) ? edge->to : edge->from);
          continue;
        }
        EdgeSpec reverse{edge->to, edge->from, false};
        if (!edgeExists(*edge, f.graph) && !(edge->bothWays && edgeExists(reverse, f.graph))) {
          sink_.error(node.source(), path, "no edge " + s + " in the " + graphName(f.graph) + " to act on");
          continue;
        }
        t.kind = TargetSpec::Kind::kEdge;
        t.from = edge->from;
        t.to = edge->to;
        t.bothWays = edge->bothWays;
      } else {
        sink_.error(node.source(), path,
                    "expected a robot id, \"leaders\", \"followers\", \"all\", \"random:N\", \"robot:N\" or an edge "
                    "\"j->i\", got \"" + s + "\"");
        continue;
      }
      f.targets.push_back(t);
    }
  }

  static std::string graphName(faults::GraphSelection g) {
    switch (g) {
      case faults::GraphSelection::kEstimation: return "estimation graph";
      case faults::GraphSelection::kControl: return "control graph";
      case faults::GraphSelection::kBoth: return "estimation or control graph";
    }
    return "graph";
  }

  void readGroups(FaultDef& f) {
    if (!table_.require("groups")) return;
    const toml::array* groups = table_.array("groups");
    if (!groups) return;
    std::set<int> seen;
    for (std::size_t g = 0; g < groups->size(); ++g) {
      const std::string path = indexPath(table_.pathOf("groups"), g);
      const toml::array* members = readArray(*groups->get(g), path, sink_);
      if (!members) continue;
      std::vector<int> group;
      for (std::size_t m = 0; m < members->size(); ++m) {
        const auto id = readInt(*members->get(m), indexPath(path, m), sink_);
        if (!id) continue;
        if (!team_.index(*id)) {
          sink_.error(members->get(m)->source(), indexPath(path, m),
                      "unknown robot id " + std::to_string(*id) + " (robots are " + team_.describeIds() + ")");
        } else if (!seen.insert(*id).second) {
          sink_.error(members->get(m)->source(), indexPath(path, m), "robot " + std::to_string(*id) + " is in two groups");
        } else {
          group.push_back(*id);
        }
      }
      f.groups.push_back(std::move(group));
    }
  }

  TableReader& table_;
  DiagnosticSink& sink_;
  const TeamIndex& team_;
  const engine::SimulationDef& sim_;
};

// Says which kind a left-over key belongs to, before the generic unknown-key report.
void reportOtherKindsKeys(TableReader& table, FaultKind kind) {
  const toml::table* raw = table.table();
  if (!raw) return;
  const auto& own = kindKeys().at(kind);
  for (const auto& [key, node] : *raw) {
    const std::string_view name = key.str();
    if (name == "id" || name == "kind" || name == "at" || name == "duration" || name == "targets") continue;
    if (std::find(own.begin(), own.end(), name) != own.end()) continue;
    for (const auto& [other, keys] : kindKeys()) {
      if (std::find(keys.begin(), keys.end(), name) == keys.end()) continue;
      table.sink().error(node.source(), table.pathOf(name),
                         "`" + std::string(name) + "` is a key of kind " + std::string(faults::faultKindName(other)) +
                             ", not of " + std::string(faults::faultKindName(kind)));
      table.get(name);  // reported here, not again as unknown
      break;
    }
  }
}

}  // namespace

std::vector<faults::FaultDef> readFaults(TableReader& root, const TeamIndex& team, const engine::SimulationDef& sim) {
  std::vector<faults::FaultDef> out;
  const toml::array* list = root.array("faults");
  if (!list) return out;
  DiagnosticSink& sink = root.sink();
  std::map<std::string, int> idLines;
  std::vector<std::string> kindNames;
  for (const auto& [kind, keys] : kindKeys()) kindNames.emplace_back(faults::faultKindName(kind));
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = indexPath("faults", i);
    const toml::table* table = readTable(*list->get(i), path, sink);
    if (!table) continue;
    TableReader reader(table, path, sink);
    std::string id;
    if (reader.require("id") && reader.string("id", id)) {
      const int line = static_cast<int>(reader.get("id")->source().begin.line);
      if (id.empty()) {
        sink.error(reader.get("id")->source(), reader.pathOf("id"), "a fault id must not be empty");
      } else if (auto seen = idLines.find(id); seen != idLines.end()) {
        sink.error(reader.get("id")->source(), reader.pathOf("id"),
                   "duplicate fault id \"" + id + "\" (already used at line " + std::to_string(seen->second) + ")");
      } else {
        idLines[id] = line;
      }
    }
    std::optional<FaultKind> kind;
    if (reader.require("kind")) {
      if (auto name = readChoiceName(*reader.get("kind"), reader.pathOf("kind"), sink, kindNames))
        kind = faults::faultKindFromName(*name);
    }
    if (!kind) {
      // Without a kind the other keys cannot be judged; they are not reported as unknown.
      continue;
    }
    FaultReader fault(reader, team, sim);
    FaultDef def = fault.read(*kind);
    def.id = id;
    reportOtherKindsKeys(reader, *kind);
    reader.finish();
    out.push_back(std::move(def));
  }
  return out;
}

faults::RecoveryDef readRecovery(TableReader& table) {
  faults::RecoveryDef out;
  std::vector<std::string> metrics;
  for (engine::Metric m : engine::kAllMetrics) metrics.emplace_back(engine::metricName(m));
  if (const toml::node* node = table.get("metric")) {
    if (auto name = readChoiceName(*node, table.pathOf("metric"), table.sink(), metrics)) out.metric = *name;
  }
  table.number("threshold", out.threshold, kPositive);
  table.number("hold", out.holdTime, kNonNegative);
  return out;
}

}  // namespace formsim::scenarios
