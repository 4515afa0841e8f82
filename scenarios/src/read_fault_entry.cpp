// Reader of one [[faults]] entry: its times and targets, as every kind has them, then the
// kind's own keys as its description lists them (read_fault_fields.cpp), each checked
// against the team, the graphs and the run. The checks across entries, and the report of
// keys that belong to other kinds, are in read_faults.cpp.
#include "fault_entry_reader.hpp"
#include "suggestions.hpp"

#include <formsim/engine/metrics.hpp>
#include <formsim/scenarios/topology.hpp>

#include "suggestions.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>

namespace formsim::scenarios {

namespace {

using faults::FaultDef;
using faults::FaultKind;
using faults::TargetSpec;

std::string unknownRobotMessage(std::int64_t id, const TeamIndex& team) {
  return "unknown robot id " + std::to_string(id) + " (robots are " + team.describeIds() + ")";
}

// The whole of `text` as a decimal integer.
std::optional<int> parseWholeInt(std::string_view text) {
  int value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}


class FaultReader {
 public:
  FaultReader(TableReader& table, const TeamIndex& team, const engine::SimulationDef& sim)
      : table_(table), sink_(table.sink()), team_(team), sim_(sim) {}

  ReadFault read(FaultKind kind) {
    out_.def = faults::makeFault(kind);
    FaultDef& f = out_.def;
    const faults::FaultKindSpec& spec = faults::faultKind(kind);
    f.sourceLine = sink_.locate(table_.where()).line;  // 0 for a fault made by --set
    if (readTime("at", f.at, /*required=*/true)) warnIfAfterTheEnd(f.at);
    if (table_.has("duration")) {
      faults::TimeSpec duration;
      if (readTime("duration", duration, /*required=*/false)) f.duration = duration;
    }
    // The graph selection decides which edges a target may name; read it first.
    if (spec.takesGraph) readGraphSelection(f);
    readTargets(spec, f);
    if (spec.takesSymmetric) table_.boolean("symmetric", f.symmetric);
    const int errorsBefore = sink_.errorCount();
    readFaultFields(table_, spec, team_, out_);
    if (spec.takesSymmetric) warnSymmetricWithoutEdges(f);
    // The checks across keys judge values that read cleanly, and only those.
    if (sink_.errorCount() == errorsBefore && targetsOk_) checkFaultFields(table_, spec, sim_, out_);
    return std::move(out_);
  }

 private:
  double period() const { return sim_.controllerPeriod(); }

  // `at` or `duration`: seconds, or { uniform = [low, high] } drawn when the run starts.
  bool readTime(std::string_view key, faults::TimeSpec& out, bool required) {
    if (required && !table_.require(key)) return false;
    const toml::node* node = table_.get(key);
    if (!node) return false;
    const std::string path = table_.pathOf(key);
    const Bounds bounds = key == "duration" ? kTimeSpan : kTime;
    if (const toml::table* range = node->as_table()) {
      TableReader reader(range, path, sink_);
      bool ok = false;
      if (reader.require("uniform")) {
        const toml::node& uniform = *reader.get("uniform");
        const std::string uniformPath = reader.pathOf("uniform");
        if (auto pair = readNumberTuple(uniform, uniformPath, sink_, 2, "[low, high]")) {
          const double low = (*pair)[0], high = (*pair)[1];
          if (std::string problem = checkBounds(low, bounds); !problem.empty()) {
            sink_.error(uniform.source(), uniformPath, "low " + problem);
          } else if (std::string highProblem = checkBounds(high, bounds); !highProblem.empty()) {
            sink_.error(uniform.source(), uniformPath, "high " + highProblem);
          } else if (high < low) {
            sink_.error(uniform.source(), uniformPath,
                        "expected [low, high] with low <= high, got [" + formatNumber(low) + ", " +
                            formatNumber(high) + "]");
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
      sink_.error(
          node->source(), path,
          "expected seconds (a number) or { uniform = [low, high] }, got " + describeNode(*node));
      return false;
    }
    const auto value = readNumber(*node, path, sink_, bounds);
    if (value) out = {*value, false, 0.0, 0.0};
    return value.has_value();
  }

  void warnIfAfterTheEnd(const faults::TimeSpec& at) {
    const double earliest = at.random ? at.low : at.value;
    if (earliest < sim_.duration) return;
    const toml::node& node = *table_.get("at");
    sink_.warning(node.source(), table_.pathOf("at"),
                  std::string(at.random ? "the earliest start, " : "the start, ") +
                      formatNumber(earliest) + " s, is not before the end of the run (" +
                      "simulation.duration = " + formatNumber(sim_.duration) +
                      " s): the fault never happens");
  }

  void readGraphSelection(FaultDef& f) {
    table_.choice("graph", f.graph,
                  {{"estimation", faults::GraphSelection::kEstimation},
                   {"control", faults::GraphSelection::kControl},
                   {"both", faults::GraphSelection::kBoth}});
  }

  bool edgeExists(int fromId, int toId, faults::GraphSelection graph) const {
    const int from = *team_.index(fromId), to = *team_.index(toId);
    const bool inEstimation = sim_.estimationGraph.hasEdge(from, to);
    const bool inControl = sim_.controlGraph.hasEdge(from, to);
    switch (graph) {
      case faults::GraphSelection::kEstimation:
        return inEstimation;
      case faults::GraphSelection::kControl:
        return inControl;
      case faults::GraphSelection::kBoth:
        return inEstimation || inControl;
    }
    return false;
  }

  static std::string graphName(faults::GraphSelection g) {
    switch (g) {
      case faults::GraphSelection::kEstimation:
        return "estimation graph";
      case faults::GraphSelection::kControl:
        return "control graph";
      case faults::GraphSelection::kBoth:
        return "estimation or control graph";
    }
    return "graph";
  }

  void readTargets(const faults::FaultKindSpec& spec, FaultDef& f) {
    if (spec.targets == faults::TargetsOf::kNone) {
      if (const toml::node* node = table_.get("targets")) {
        std::string keys;
        for (const faults::FaultField& field : spec.fields)
          if (field.type == faults::FaultField::Type::kGroups || field.type == faults::FaultField::Type::kRobotId)
            keys += std::string(keys.empty() ? "`" : " and `") + std::string(field.key) + "`";
        sink_.error(node->source(), table_.pathOf("targets"),
                    kindName(f.kind()) + " takes no `targets`: its robots are " +
                        (keys.find(" and ") == std::string::npos ? "in " : "") + keys);
      }
      return;
    }
    const std::string_view why = spec.targetsRequiredBecause;
    if (!why.empty() && !table_.has("targets")) {
      sink_.error(table_.where(), table_.path(),
                  "missing required key `targets` (" + std::string(why) + ")");
      return;
    }
    const toml::array* list = table_.array("targets");
    if (!list) return;
    const std::string listPath = table_.pathOf("targets");
    if (list->empty()) {
      sink_.error(list->source(), listPath,
                  "expected at least one target; leave `targets` out for " +
                      std::string(isLinkFault(f.kind()) ? "every link" : "every robot"));
      targetsOk_ = false;
      return;
    }
    const int errorsBefore = sink_.errorCount();
    for (std::size_t i = 0; i < list->size(); ++i) {
      const toml::node& node = *list->get(i);
      if (std::optional<TargetSpec> t = readTarget(f, node, indexPath(listPath, i))) {
        f.targets.push_back(*t);
      }
    }
    targetsOk_ = sink_.errorCount() == errorsBefore;
  }

  std::optional<TargetSpec> readTarget(const FaultDef& f, const toml::node& node,
                                       const std::string& path) {
    const std::string kind = kindName(f.kind());
    if (const auto* integer = node.as_integer()) {
      const std::int64_t raw = integer->get();
      const bool fits =
          raw >= std::numeric_limits<int>::min() && raw <= std::numeric_limits<int>::max();
      if (!fits || !team_.index(static_cast<int>(raw))) {
        sink_.error(node.source(), path, unknownRobotMessage(raw, team_));
        return std::nullopt;
      }
      const int id = static_cast<int>(raw);
      out_.robotTargets.push_back({id, node.source(), path});
      return TargetSpec{.kind = TargetSpec::Kind::kRobot, .robotId = id};
    }
    const auto* text = node.as_string();
    if (!text) {
      sink_.error(node.source(), path,
                  "expected a robot id or a selector string, got " + describeNode(node));
      return std::nullopt;
    }
    const std::string s = text->get();
    // A joining robot is one that is not there yet: "random:N" draws among those.
    const bool joining = faults::faultKind(f.kind()).targetsInactive;
    if (joining && s != "all" && !s.starts_with("random:")) {
      sink_.error(node.source(), path,
                  "robot_join takes robot ids, \"random:N\" or \"all\" (of the robots with "
                  "`active = false`), got " +
                      quote(s));
      return std::nullopt;
    }
    out_.selectorTargets = true;
    TargetSpec t;
    const int teamSize = static_cast<int>(
        joining ? std::count_if(sim_.robots.begin(), sim_.robots.end(),
                                [](const engine::RobotDef& r) { return !r.active; })
                : team_.ids.size());
    if (joining && teamSize == 0) {
      sink_.error(node.source(), path,
                  quote(s) + " joins robots with `active = false`, and there are none");
      return std::nullopt;
    }
    if (s == "leaders") {
      t.kind = TargetSpec::Kind::kLeaders;
    } else if (s == "followers") {
      t.kind = TargetSpec::Kind::kFollowers;
    } else if (s == "all") {
      t.kind = TargetSpec::Kind::kAll;
    } else if (s.starts_with("random:")) {
      t.kind = TargetSpec::Kind::kRandom;
      t.count = parseWholeInt(std::string_view(s).substr(7)).value_or(0);
      if (t.count < 1 || t.count > teamSize) {
        sink_.error(node.source(), path,
                    "expected \"random:N\" with N in 1.." + std::to_string(teamSize) +
                        (joining ? " (the robots with `active = false`)" : "") + ", got " +
                        quote(s));
        return std::nullopt;
      }
    } else if (s.starts_with("robot:")) {
      const std::optional<int> id = parseWholeInt(std::string_view(s).substr(6));
      if (!id) {
        sink_.error(node.source(), path, "expected \"robot:N\" with a robot id N, got " + quote(s));
        return std::nullopt;
      }
      if (!team_.index(*id)) {
        sink_.error(node.source(), path, unknownRobotMessage(*id, team_));
        return std::nullopt;
      }
      if (!isLinkFault(f.kind())) {
        sink_.error(node.source(), path,
                    quote(s) + " selects the links of robot " + std::to_string(*id) + ", but " +
                        kind + " acts on robots: write " + std::to_string(*id));
        return std::nullopt;
      }
      t.kind = TargetSpec::Kind::kRobotLinks;
      t.robotId = *id;
    } else if (const std::optional<EdgeSpec> edge = parseEdgeSpec(s)) {
      if (!isLinkFault(f.kind())) {
        sink_.error(node.source(), path,
                    quote(s) + " is an edge, but " + kind +
                        " acts on robots: name them by id or with a selector");
        return std::nullopt;
      }
      for (const int id : {edge->from, edge->to}) {
        if (!team_.index(id)) {
          sink_.error(node.source(), path, unknownRobotMessage(id, team_));
          return std::nullopt;
        }
      }
      const bool exists = edgeExists(edge->from, edge->to, f.graph) ||
                          (edge->bothWays && edgeExists(edge->to, edge->from, f.graph));
      if (!exists) {
        sink_.error(node.source(), path,
                    "no edge " + s + " in the " + graphName(f.graph) + " to act on");
        return std::nullopt;
      }
      t.kind = TargetSpec::Kind::kEdge;
      t.from = edge->from;
      t.to = edge->to;
      t.bothWays = edge->bothWays;
    } else {
      std::string message =
          isLinkFault(f.kind())
              ? "expected a robot id, \"leaders\", \"followers\", \"all\", \"random:N\", "
                "\"robot:N\" or an edge \"j->i\", got " +
                    quote(s)
              : "expected a robot id, \"leaders\", \"followers\", \"all\" or \"random:N\", got " +
                    quote(s);
      const std::vector<std::string> selectors{"leaders", "followers", "all"};
      if (const auto match = closestMatch(s, selectors))
        message += "; did you mean " + quote(*match) + "?";
      sink_.error(node.source(), path, std::move(message));
      return std::nullopt;
    }
    return t;
  }

  // `symmetric` adds the reverse of each "j->i" target; any other target already takes
  // the links both ways.
  void warnSymmetricWithoutEdges(const FaultDef& f) {
    if (!table_.has("symmetric") || !f.symmetric || !targetsOk_) return;
    const bool oneWayEdge = std::any_of(
        f.targets.begin(), f.targets.end(),
        [](const TargetSpec& t) { return t.kind == TargetSpec::Kind::kEdge && !t.bothWays; });
    if (!oneWayEdge) table_.warnIgnored("symmetric", "without an edge target \"j->i\"");
  }

  TableReader& table_;
  DiagnosticSink& sink_;
  const TeamIndex& team_;
  const engine::SimulationDef& sim_;
  ReadFault out_;
  bool targetsOk_ = true;
};

}  // namespace

ReadFault readFaultEntry(TableReader& table, FaultKind kind, const TeamIndex& team,
                         const engine::SimulationDef& sim) {
  return FaultReader(table, team, sim).read(kind);
}

}  // namespace formsim::scenarios
