// [[expect]]: temporal assertions over the recorded metrics (docs/expectations.md).
#include "expectation_reader.hpp"

#include "suggestions.hpp"

#include <formsim/faults/recovery.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <string>

namespace formsim::scenarios {

namespace {

struct TestKey {
  std::string_view key;
  ExpectTest test;
  ExpectStatistic statistic;
};

constexpr TestKey kTestKeys[] = {
    {"max_below", ExpectTest::kBelow, ExpectStatistic::kMax},
    {"max_above", ExpectTest::kAbove, ExpectStatistic::kMax},
    {"mean_below", ExpectTest::kBelow, ExpectStatistic::kMean},
    {"mean_above", ExpectTest::kAbove, ExpectStatistic::kMean},
    {"min_below", ExpectTest::kBelow, ExpectStatistic::kMin},
    {"min_above", ExpectTest::kAbove, ExpectStatistic::kMin},
    {"final_below", ExpectTest::kBelow, ExpectStatistic::kFinal},
    {"final_above", ExpectTest::kAbove, ExpectStatistic::kFinal},
    {"total_below", ExpectTest::kBelow, ExpectStatistic::kTotal},
    {"total_above", ExpectTest::kAbove, ExpectStatistic::kTotal},
    {"recovers_below", ExpectTest::kRecovery, ExpectStatistic::kMax},
};

std::string testKeyList() {
  std::string out;
  for (std::size_t i = 0; i < std::size(kTestKeys); ++i) {
    out += (i == 0 ? "" : i + 1 == std::size(kTestKeys) ? " or " : ", ");
    out += "`" + std::string(kTestKeys[i].key) + "`";
  }
  return out;
}

class ExpectReader {
 public:
  ExpectReader(TableReader& table, const TeamIndex& team, const engine::SimulationDef& sim,
               const std::vector<faults::FaultDef>& faults, const faults::RecoveryDef& recovery)
      : table_(table), sink_(table.sink()), team_(team), sim_(sim), faults_(faults), recovery_(recovery) {}

  /// The entry, or nullopt when it has an error (reported).
  std::optional<ExpectationDef> read() {
    const int errorsBefore = sink_.errorCount();
    ExpectationDef def;
    def.sourceLine = table_.present() ? static_cast<int>(table_.where().begin.line) : 0;
    const bool named = table_.string("name", def.name);
    if (named && def.name.empty())
      sink_.error(table_.get("name")->source(), table_.pathOf("name"), "an expectation name must not be empty");
    readMetric(def);
    readRobots(def);
    readTest(def);
    readWindow(def);
    table_.finish();
    if (sink_.errorCount() != errorsBefore) return std::nullopt;
    if (def.name.empty()) def.name = describeExpectation(def);
    warnIfBeyondTheRun(def);
    return def;
  }

 private:
  void error(std::string_view key, std::string message) {
    const toml::node* node = table_.get(key);
    sink_.error(node ? node->source() : table_.where(), node ? table_.pathOf(key) : table_.path(),
                std::move(message));
  }

  void readMetric(ExpectationDef& def) {
    if (!table_.require("metric")) return;
    std::vector<std::string> names;
    for (engine::Metric m : engine::kAllMetrics) names.emplace_back(engine::metricName(m));
    for (CollisionSignal c : kCollisionSignals) names.emplace_back(collisionSignalName(c));
    if (auto name = readChoiceName(*table_.get("metric"), table_.pathOf("metric"), sink_, names)) {
      def.metric = faults::metricFromName(*name).value_or(engine::Metric::kFormationError);
      for (CollisionSignal c : kCollisionSignals)
        if (*name == collisionSignalName(c)) def.collision = c;
      metricValid_ = true;
    }
  }

  bool checkRobotId(const toml::node& node, const std::string& path, int& id) {
    const std::optional<int> value = readInt(node, path, sink_);
    if (!value) return false;
    if (!team_.index(*value)) {
      sink_.error(node.source(), path,
                  "unknown robot " + std::to_string(*value) + "; the robots are " + team_.describeIds());
      return false;
    }
    id = *value;
    return true;
  }

  void readRobots(ExpectationDef& def) {
    const toml::node* node = table_.get("robot");
    if (!node) return;
    const std::string path = table_.pathOf("robot");
    if (node->is_string()) {
      const std::vector<std::string> names{"each", "followers", "leaders"};
      const auto name = readChoiceName(*node, path, sink_, names);
      if (!name) return;
      def.robots = *name == "each" ? RobotSelection::kEach
                   : *name == "followers" ? RobotSelection::kFollowers
                                          : RobotSelection::kLeaders;
      if (def.robots != RobotSelection::kEach) {
        const bool wantLeaders = def.robots == RobotSelection::kLeaders;
        const bool any = std::any_of(sim_.robots.begin(), sim_.robots.end(), [&](const engine::RobotDef& r) {
          return (r.role == engine::Role::kLeader) == wantLeaders;
        });
        if (!any) sink_.error(node->source(), path, "the team has no " + *name + " at t = 0");
      }
    } else if (const toml::array* list = node->as_array()) {
      def.robots = RobotSelection::kListed;
      if (list->empty()) sink_.error(node->source(), path, "an empty list watches no robot");
      for (std::size_t i = 0; i < list->size(); ++i) {
        int id = 0;
        if (!checkRobotId(*list->get(i), indexPath(path, i), id)) continue;
        if (std::find(def.robotIds.begin(), def.robotIds.end(), id) != def.robotIds.end()) {
          sink_.error(list->get(i)->source(), indexPath(path, i), "robot " + std::to_string(id) + " is listed twice");
          continue;
        }
        def.robotIds.push_back(id);
      }
    } else if (node->is_integer()) {
      int id = 0;
      def.robots = RobotSelection::kListed;
      if (checkRobotId(*node, path, id)) def.robotIds.push_back(id);
    } else {
      sink_.error(node->source(), path,
                  "expected a robot id, a list of ids, or \"each\", \"followers\" or \"leaders\", got " +
                      describeNode(*node));
      return;
    }
    if (metricValid_ && def.collision == CollisionSignal::kNone && def.metric == engine::Metric::kFormationError) {
      sink_.error(node->source(), path,
                  "formation_error_m is a team metric (the mean over robot pairs): remove `robot`, or "
                  "watch estimation_error_m, estimation_error_rad or tracking_error_m");
    }
  }

  void readTest(ExpectationDef& def) {
    const TestKey* chosen = nullptr;
    for (const TestKey& k : kTestKeys) {
      const toml::node* node = table_.get(k.key);
      if (!node) continue;
      if (chosen) {
        sink_.error(node->source(), table_.pathOf(k.key),
                    "`" + std::string(chosen->key) + "` and `" + std::string(k.key) +
                        "` cannot be combined: one test per [[expect]] entry");
        continue;
      }
      chosen = &k;
      if (auto value = readNumber(*node, table_.pathOf(k.key), sink_, kNonNegative)) def.threshold = *value;
    }
    if (!chosen) {
      sink_.error(table_.where(), table_.path(), "missing the test: one of " + testKeyList());
      return;
    }
    def.test = chosen->test;
    def.statistic = chosen->statistic;
    checkTestFitsSignal(def, chosen->key);
  }

  // A sum is a count or a time only for the collision counts; a recovery is the error
  // metrics' (one definition with [recovery]).
  void checkTestFitsSignal(const ExpectationDef& def, std::string_view key) {
    if (!metricValid_) return;
    const bool counted = def.collision == CollisionSignal::kContacts || def.collision == CollisionSignal::kContactTime;
    if (def.statistic == ExpectStatistic::kTotal && def.test != ExpectTest::kRecovery && !counted) {
      error(key, "`" + std::string(key) + "` sums the window's samples: it applies to contacts and contact_time_s, not to " +
                     signalName(def));
    }
    if (def.test == ExpectTest::kRecovery && def.collision != CollisionSignal::kNone) {
      error(key, "`recovers_below` judges an error metric's recovery, not " + signalName(def) +
                     "; bound it over the recovery with `through_recovery` instead");
    }
  }

  // A fault id named by `key`, checked against [[faults]].
  const faults::FaultDef* readFaultId(std::string_view key, std::string& out) {
    if (!table_.string(key, out)) return nullptr;
    for (const faults::FaultDef& f : faults_)
      if (f.id == out) return &f;
    std::vector<std::string> ids;
    for (const faults::FaultDef& f : faults_) ids.push_back(f.id);
    if (ids.empty()) {
      error(key, "unknown fault " + quote(out) + ": the scenario has no [[faults]]");
    } else {
      std::string list;
      for (std::size_t i = 0; i < ids.size(); ++i) list += (i ? ", " : "") + quote(ids[i]);
      error(key, "unknown fault " + quote(out) + didYouMean(out, ids) + " (the faults are " + list + ")");
    }
    return nullptr;
  }

  void readWindow(ExpectationDef& def) {
    const bool recovery = def.test == ExpectTest::kRecovery;
    const faults::FaultDef* fault = readFaultId("fault", def.fault);
    std::string during, through;
    const faults::FaultDef* duringFault = readFaultId("during", during);
    const faults::FaultDef* throughFault = readFaultId("through_recovery", through);
    const bool hasFault = table_.has("fault"), hasDuring = table_.has("during");
    if (table_.has("through_recovery")) {
      readThroughRecovery(def, throughFault, through);
    } else if (hasDuring) {
      if (hasFault) error("during", "`during` and `fault` cannot be combined: `during` is the fault's window");
      for (std::string_view key : {"from", "to", "since"})
        if (table_.has(key))
          error(key, "`" + std::string(key) + "` cannot be combined with `during`: the window is the fault's "
                     "active interval");
      if (recovery) error("during", "a recovery is judged after a fault: use `fault`, not `during`");
      if (duringFault) {
        def.fault = during;
        def.during = true;
      }
      table_.get("from");
      table_.get("to");
      table_.get("since");
    } else {
      const toml::node* since = table_.get("since");
      if (since && !hasFault) error("since", "`since` needs `fault`: it says which time of the fault counts");
      if (since && hasFault) {
        const auto edge = readChoice<FaultEdge>(*since, table_.pathOf("since"), sink_,
                                                {{"start", FaultEdge::kStart}, {"end", FaultEdge::kEnd}});
        if (edge) def.edge = *edge;
        if (edge == FaultEdge::kEnd && fault && !fault->duration)
          error("since", "fault " + quote(def.fault) + " is permanent (it has no `duration`), so it has no end");
      }
      if (fault && def.edge == FaultEdge::kDefault) def.edge = fault->duration ? FaultEdge::kEnd : FaultEdge::kStart;
      table_.number("from", def.from, hasFault ? kRelativeTime : kTime);
      if (const toml::node* to = table_.get("to")) {
        if (recovery) {
          error("to", "`to` does not apply to `recovers_below`: its deadline is `within`");
        } else if (table_.number("to", def.to, kTime) && def.to <= def.from) {
          error("to", "the window must end after it starts: `to` = " + formatNumber(def.to) + " is not after `from` = " +
                          formatNumber(def.from));
        }
        (void)to;
      }
    }
    if (recovery) {
      if (table_.require("within")) table_.number("within", def.within, kTimeSpan);
      // Unless the entry overrides it, the hold is [recovery]'s: one definition of recovery.
      def.hold = recovery_.holdTime;
      table_.number("hold", def.hold, kTime);
      def.scenarioRecovery = recovery_;
    } else {
      for (std::string_view key : {"within", "hold"})
        if (table_.get(key)) error(key, "`" + std::string(key) + "` applies only to `recovers_below`");
    }
  }

  // `through_recovery`: the fault's start until the team recovered, a window of its own.
  void readThroughRecovery(ExpectationDef& def, const faults::FaultDef* fault, const std::string& id) {
    for (std::string_view key : {"fault", "during", "from", "to", "since"}) {
      if (table_.has(key))
        error(key, "`" + std::string(key) + "` cannot be combined with `through_recovery`: the window is the fault "
                   "and its recovery");
      table_.get(key);
    }
    if (def.test == ExpectTest::kRecovery)
      error("through_recovery", "`recovers_below` has its own window: use `fault`, not `through_recovery`");
    if (fault) {
      def.fault = id;
      def.throughRecovery = true;
    }
  }

  // A window that starts after the run's end is not judged: said once, here, when the
  // times are known (fixed fault times).
  void warnIfBeyondTheRun(const ExpectationDef& def) {
    std::optional<double> start = def.from;
    if (!def.fault.empty()) {
      start.reset();
      for (const faults::FaultDef& f : faults_) {
        if (f.id != def.fault || f.at.random) continue;
        const bool useEnd = !def.during && def.edge == FaultEdge::kEnd;
        if (useEnd && (!f.duration || f.duration->random)) continue;
        start = f.at.value + (useEnd ? f.duration->value : 0.0) + (def.during ? 0.0 : def.from);
      }
    }
    if (start && *start > sim_.duration) {
      sink_.warning(table_.where(), table_.path(),
                    "the window starts at " + formatNumber(*start) + " s, after the run ends (" +
                        formatNumber(sim_.duration) + " s): the expectation will not be judged");
    }
  }

  TableReader& table_;
  DiagnosticSink& sink_;
  const TeamIndex& team_;
  const engine::SimulationDef& sim_;
  const std::vector<faults::FaultDef>& faults_;
  const faults::RecoveryDef& recovery_;
  bool metricValid_ = false;
};

}  // namespace

std::vector<ExpectationDef> readExpectations(TableReader& root, const TeamIndex& team,
                                             const engine::SimulationDef& sim,
                                             const std::vector<faults::FaultDef>& faults,
                                             const faults::RecoveryDef& recovery) {
  std::vector<ExpectationDef> out;
  DiagnosticSink& sink = root.sink();
  const toml::node* node = root.get("expect");
  if (!node) return out;
  const toml::array* list = node->as_array();
  if (!list) {
    sink.error(node->source(), "expect",
               "expected an array of tables (one [[expect]] entry per expectation), got " + describeNode(*node));
    return out;
  }
  std::map<std::string, int> lineOfName;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = indexPath("expect", i);
    const toml::table* table = readTable(*list->get(i), path, sink);
    if (!table) continue;
    TableReader reader(table, path, sink);
    std::optional<ExpectationDef> def = ExpectReader(reader, team, sim, faults, recovery).read();
    if (!def) continue;
    if (table->contains("name")) {
      const auto [seen, fresh] = lineOfName.emplace(def->name, def->sourceLine);
      if (!fresh) {
        sink.error(table->get("name")->source(), reader.pathOf("name"),
                   "duplicate expectation name " + quote(def->name) + " (already used at line " +
                       std::to_string(seen->second) + ")");
        continue;
      }
    }
    out.push_back(std::move(*def));
  }
  return out;
}

}  // namespace formsim::scenarios
