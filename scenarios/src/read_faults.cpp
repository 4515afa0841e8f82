// Reader of [[faults]] and [recovery]: one table per fault (read_fault_entry.cpp reads its
// keys), ids checked for uniqueness. A key that belongs to another kind is reported as
// such, so that a fault copied and edited from another kind says what is left over. Checks
// that need the whole file (is this robot a leader by the time the fault acts? does some
// robot_join bring it in?) run once every fault has been read.
#include "fault_readers.hpp"

#include "fault_entry_reader.hpp"

#include <formsim/engine/metrics.hpp>
#include <formsim/scenarios/topology.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace formsim::scenarios {

namespace {

using faults::FaultDef;
using faults::FaultKind;

constexpr std::string_view kCommonKeys[] = {"id", "kind", "at", "duration", "targets"};

// The keys each kind takes beyond the common ones, from its description.
std::vector<std::string_view> ownKeys(const faults::FaultKindSpec& spec) {
  std::vector<std::string_view> keys;
  if (spec.takesGraph) keys.push_back("graph");
  if (spec.takesSymmetric) keys.push_back("symmetric");
  for (const faults::FaultField& f : spec.fields) keys.push_back(f.key);
  return keys;
}

// Says which kinds a left-over key belongs to, before the generic unknown-key report.
void reportOtherKindsKeys(TableReader& table, FaultKind kind) {
  const toml::table* raw = table.table();
  if (!raw) return;
  const auto own = ownKeys(faults::faultKind(kind));
  for (const auto& [key, node] : *raw) {
    const std::string_view name = key.str();
    if (std::find(std::begin(kCommonKeys), std::end(kCommonKeys), name) != std::end(kCommonKeys))
      continue;
    if (std::find(own.begin(), own.end(), name) != own.end()) continue;
    std::vector<std::string> owners;
    for (const faults::FaultKindSpec* other : faults::faultKinds()) {
      const auto keys = ownKeys(*other);
      if (std::find(keys.begin(), keys.end(), name) != keys.end()) owners.emplace_back(other->name);
    }
    if (owners.empty()) continue;  // unknown everywhere: finish() reports it
    std::string list;
    for (std::size_t i = 0; i < owners.size(); ++i) {
      list += (i == 0 ? "" : i + 1 == owners.size() ? " and " : ", ") + owners[i];
    }
    const toml::source_region& where = key.source().begin.line > 0 ? key.source() : node.source();
    table.sink().error(where, table.pathOf(name),
                       "`" + std::string(name) + "` is a key of " +
                           (owners.size() == 1 ? "kind " : "kinds ") + list + ", not of " +
                           kindName(kind));
    table.get(name);  // reported here, not again as unknown
  }
}

// The checks that need every fault: a robot that is not a leader, or not in the team, when
// the fault acts on it may still become one through another fault.
void checkAcrossFaults(const std::vector<ReadFault>& read, const TeamIndex& team,
                       const engine::SimulationDef& sim, DiagnosticSink& sink) {
  std::set<int> mayLead;  // ids some fault makes leaders
  bool anyoneMayLead = false;
  std::set<int> joining;       // ids some robot_join brings in
  bool anyoneMayJoin = false;  // a robot_join draws its robots, or takes them all
  for (const ReadFault& r : read) {
    const FaultKind kind = r.def.kind();
    if (kind == FaultKind::kLeaderAdd ||
        (kind == FaultKind::kRoleChange && r.def.as<faults::RoleChange>().role == engine::Role::kLeader)) {
      for (const RobotSite& s : r.robotTargets) mayLead.insert(s.id);
      anyoneMayLead = anyoneMayLead || r.selectorTargets;
    }
    if (kind == FaultKind::kLeaderSwitch && r.robotKeys.contains("to")) mayLead.insert(r.robotKeys.at("to").id);
    if (kind == FaultKind::kRobotJoin) {
      for (const RobotSite& s : r.robotTargets) joining.insert(s.id);
      anyoneMayJoin = anyoneMayJoin || r.selectorTargets;
    }
  }
  auto robot = [&](int id) -> const engine::RobotDef& { return sim.robots[*team.index(id)]; };
  auto warnNotLeader = [&](const RobotSite& site, std::string_view what) {
    if (robot(site.id).role == engine::Role::kLeader || mayLead.contains(site.id) || anyoneMayLead)
      return;
    sink.warning(site.where, site.path,
                 "robot " + std::to_string(site.id) + " is not a leader at t = 0, and no " +
                     "leader_add or leader_switch makes it one: " + std::string(what));
  };
  for (const ReadFault& r : read) {
    const FaultKind kind = r.def.kind();
    if (kind == FaultKind::kLeaderRemove) {
      for (const RobotSite& s : r.robotTargets)
        warnNotLeader(s, "there is no leadership to remove");
    }
    if (kind == FaultKind::kByzantineLeader) {
      for (const RobotSite& s : r.robotTargets) warnNotLeader(s, "it is a byzantine follower");
    }
    if (kind == FaultKind::kLeaderSwitch && r.robotKeys.contains("from")) {
      warnNotLeader(r.robotKeys.at("from"),
                    "leadership only moves to robot " + std::to_string(r.def.as<faults::LeaderSwitch>().to));
    }
    // Robot faults on a robot that is never in the team do nothing.
    if (isLinkFault(kind) || kind == FaultKind::kRobotJoin) continue;
    for (const RobotSite& s : r.robotTargets) {
      if (robot(s.id).active || joining.contains(s.id) || anyoneMayJoin) continue;
      sink.warning(s.where, s.path,
                   "robot " + std::to_string(s.id) + " has `active = false` and no robot_join " +
                       "brings it in: the fault has no effect on it");
    }
  }
}

}  // namespace

namespace {

// Reads each entry of `list`, the first as faults[firstIndex]; `firstUse` holds the ids
// taken so far (id -> where), and gets these entries' ids.
std::vector<ReadFault> readEntries(const toml::array& list, std::size_t firstIndex,
                                   std::map<std::string, std::string>& firstUse,
                                   const TeamIndex& team, const engine::SimulationDef& sim,
                                   DiagnosticSink& sink) {
  std::vector<std::string> kindNames;
  for (const faults::FaultKindSpec* spec : faults::faultKinds()) kindNames.emplace_back(spec->name);
  std::vector<ReadFault> read;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = indexPath("faults", firstIndex + i);
    const toml::table* table = readTable(*list.get(i), path, sink);
    if (!table) continue;
    TableReader reader(table, path, sink);
    std::string id;
    if (reader.require("id") && reader.string("id", id)) {
      const toml::node& idNode = *reader.get("id");
      const int line = sink.locate(table->source()).line;
      if (id.empty()) {
        sink.error(idNode.source(), reader.pathOf("id"), "a fault id must not be empty");
      } else if (const auto seen = firstUse.find(id); seen != firstUse.end()) {
        sink.error(idNode.source(), reader.pathOf("id"),
                   "duplicate fault id \"" + id + "\" (already used by " + seen->second + ")");
      } else {
        firstUse[id] = line > 0 ? "the fault at line " + std::to_string(line) : path;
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
    ReadFault r = readFaultEntry(reader, *kind, team, sim);
    r.def.id = id;
    reportOtherKindsKeys(reader, *kind);
    reader.finish();
    read.push_back(std::move(r));
  }
  return read;
}

}  // namespace

std::vector<faults::FaultDef> readFaults(TableReader& root, const TeamIndex& team,
                                         const engine::SimulationDef& sim) {
  std::vector<faults::FaultDef> out;
  DiagnosticSink& sink = root.sink();
  const toml::node* node = root.get("faults");
  if (!node) return out;
  const toml::array* list = node->as_array();
  if (!list) {
    sink.error(
        node->source(), "faults",
        "expected an array of tables (one [[faults]] entry per fault), got " + describeNode(*node));
    return out;
  }
  std::map<std::string, std::string> firstUse;  // fault id -> where it was first used
  std::vector<ReadFault> read = readEntries(*list, 0, firstUse, team, sim, sink);
  checkAcrossFaults(read, team, sim, sink);
  for (ReadFault& r : read) out.push_back(std::move(r.def));
  return out;
}

std::optional<faults::FaultDef> readLiveFault(const toml::table& entry, std::size_t index,
                                              std::span<const std::string> takenIds,
                                              const engine::SimulationDef& sim,
                                              DiagnosticSink& sink) {
  std::map<std::string, std::string> firstUse;
  for (const std::string& id : takenIds) firstUse[id] = "a fault of the run";
  const TeamIndex team(sim.robots);
  const int errorsBefore = sink.errorCount();
  std::vector<ReadFault> read = readEntries(toml::array{entry}, index, firstUse, team, sim, sink);
  if (read.empty() || sink.errorCount() != errorsBefore) return std::nullopt;
  return std::move(read.front().def);
}

faults::RecoveryDef readRecovery(TableReader& table, bool hasFaults) {
  faults::RecoveryDef out;
  std::vector<std::string> metrics;
  for (engine::Metric m : engine::kAllMetrics) metrics.emplace_back(engine::metricName(m));
  if (const toml::node* node = table.get("metric")) {
    if (auto name = readChoiceName(*node, table.pathOf("metric"), table.sink(), metrics))
      out.metric = *name;
  }
  table.number("threshold", out.threshold, kPositive);
  table.number("hold", out.holdTime, kTime);
  if (table.present() && !hasFaults) {
    table.sink().warning(table.where(), table.path(),
                         "has no effect without [[faults]]: recovery is judged around faults");
  }
  return out;
}

}  // namespace formsim::scenarios
