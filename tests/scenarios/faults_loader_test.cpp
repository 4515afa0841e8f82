// [[faults]] as the loader reads them: one test per class of malformed fault definition
// (ids, times, targets, selectors, ranges), each asserting where the diagnostic points.
#include "faults_loader_support.hpp"

#include <formsim/scenarios/loader.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace formsim::scenarios {
namespace {

using faults::FaultDef;
using faults::FaultKind;
using faults::TargetSpec;
using testing::badFile;
using testing::dump;
using testing::expectAt;
using testing::expectOne;
using testing::findDiagnostic;
using testing::kTeam;
using testing::lineOf;
using testing::load;
using testing::withTeam;

TEST(FaultsLoader, TheTeamAloneLoadsCleanly) {
  const LoadResult result = load(std::string(kTeam));
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_TRUE(result.diagnostics.empty()) << dump(result);
  EXPECT_TRUE(result.scenario->faults.empty());
}

TEST(FaultsLoader, UnknownKindSuggestsTheClosest) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "robot_los"
at = 5
mode = "halt"
)");
  const LoadResult result = load(text);
  EXPECT_FALSE(result.ok());
  const Diagnostic* d = expectOne(result, text, "faults[0].kind", "robot_los");
  EXPECT_NE(d->message.find("got \"robot_los\"; did you mean \"robot_loss\"?"), std::string::npos)
      << d->message;
  EXPECT_NE(d->message.find("\"byzantine_leader\""), std::string::npos) << d->message;
  // Without a kind, `mode` cannot be judged and is not called unknown.
  EXPECT_EQ(findDiagnostic(result, "faults[0].mode"), nullptr) << dump(result);
}

TEST(FaultsLoader, MissingIdIsReportedAtTheEntry) {
  const std::string text = withTeam(R"([[faults]]
kind = "robot_loss"
at = 5
targets = [2]
)");
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults[0]", "[[faults]]");
  EXPECT_EQ(d->message, "missing required key `id`");
}

TEST(FaultsLoader, DuplicateIdNamesTheFirstEntry) {
  const std::string file = badFile("faults_duplicate_id.toml");
  const LoadResult result = loadScenarioFile(file);
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(testing::count(result, Severity::kError), 1) << dump(result);
  const Diagnostic* d = findDiagnostic(result, "faults[1].id");
  expectAt(result, d, file, 48);
  EXPECT_EQ(d->message, "duplicate fault id \"loss\" (already used by the fault at line 41)");
}

TEST(FaultsLoader, BadStartTimes) {
  const std::string file = badFile("faults_bad_at.toml");
  const LoadResult result = loadScenarioFile(file);
  EXPECT_FALSE(result.ok());
  struct Expected {
    const char* keyPath;
    int line;
    const char* message;
  };
  const Expected expected[] = {
      {"faults[0].at", 44, "must be between 0 and 1000000000, got -1"},
      {"faults[1].at.uniform", 49, "expected [low, high] with low <= high, got [20, 10]"},
      {"faults[2].at", 54,
       "expected seconds (a number) or { uniform = [low, high] }, got string \"soon\""},
      {"faults[3].at", 59, "missing required key `uniform`"},
      {"faults[3].at.unifrom", 59, "unknown key `unifrom`; did you mean `uniform`?"},
      {"faults[4].duration", 65, "must be > 0 and <= 1000000000, got 0"},
      {"faults[5].at.uniform", 70, "low must be between 0 and 1000000000, got -2"},
  };
  ASSERT_EQ(result.diagnostics.size(), std::size(expected)) << dump(result);
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const Diagnostic& d = result.diagnostics[i];
    EXPECT_EQ(d.keyPath, expected[i].keyPath) << d.format();
    EXPECT_EQ(d.where.line, expected[i].line) << d.format();
    EXPECT_EQ(d.message, expected[i].message) << d.format();
    EXPECT_NE(d.format().find(file + ":" + std::to_string(expected[i].line) + ":"),
              std::string::npos);
  }
}

TEST(FaultsLoader, MissingAtIsAnError) {
  const std::string text =
      withTeam("[[faults]]\nid = \"a\"\nkind = \"leader_add\"\ntargets = [2]\n");
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults[0]", "[[faults]]");
  EXPECT_EQ(d->message, "missing required key `at`");
}

TEST(FaultsLoader, UnknownRobotIdInTargetsListsTheTeam) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "sensor"
at = 5
targets = [2,
           7]
bias = [0.01, 0, 0]
)");
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults[0].targets[1]", "7]");
  EXPECT_EQ(d->message, "unknown robot id 7 (robots are 1..5)");
}

TEST(FaultsLoader, UnknownRobotIdInAnEdgeOrRobotSelector) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "link_dropout"
at = 5
targets = ["1->9", "robot:8"]
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 2) << dump(result);
  const Diagnostic* edge = findDiagnostic(result, "faults[0].targets[0]");
  expectAt(result, edge, "test.toml", lineOf(text, "1->9"));
  EXPECT_EQ(edge->message, "unknown robot id 9 (robots are 1..5)");
  const Diagnostic* links = findDiagnostic(result, "faults[0].targets[1]");
  ASSERT_NE(links, nullptr) << dump(result);
  EXPECT_EQ(links->message, "unknown robot id 8 (robots are 1..5)");
}

TEST(FaultsLoader, AnEdgeMustBeInTheSelectedGraph) {
  // 2->1 is a control edge (1<->2) but not an estimation edge.
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "link_dropout"
at = 5
graph = "estimation"
targets = ["1->2", "2->1"]

[[faults]]
id = "b"
kind = "comm_delay"
at = 5
graph = "control"
targets = ["2->1", "4<->3"]
)");
  const LoadResult result = load(text);
  const Diagnostic* d =
      expectOne(result, text, "faults[0].targets[1]", "targets = [\"1->2\", \"2->1\"]");
  EXPECT_EQ(d->message, "no edge 2->1 in the estimation graph to act on");
  // Both are control edges; "1->2" is an estimation edge.
  EXPECT_EQ(findDiagnostic(result, "faults[1].targets[0]"), nullptr);
  EXPECT_EQ(findDiagnostic(result, "faults[0].targets[0]"), nullptr);
}

TEST(FaultsLoader, AnEdgeInNeitherGraph) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "comm_delay"
at = 5
targets = ["3->1"]
)");
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults[0].targets[0]", "3->1");
  EXPECT_EQ(d->message, "no edge 3->1 in the estimation or control graph to act on");
}

TEST(FaultsLoader, AnEdgeTargetOnARobotFault) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "robot_loss"
at = 5
targets = ["1->2"]

[[faults]]
id = "b"
kind = "sensor"
at = 5
targets = ["robot:3"]
stuck = true
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 2) << dump(result);
  const Diagnostic* edge = findDiagnostic(result, "faults[0].targets[0]");
  expectAt(result, edge, "test.toml", lineOf(text, "\"1->2\"]"));
  EXPECT_EQ(
      edge->message,
      "\"1->2\" is an edge, but robot_loss acts on robots: name them by id or with a selector");
  const Diagnostic* links = findDiagnostic(result, "faults[1].targets[0]");
  expectAt(result, links, "test.toml", lineOf(text, "robot:3"));
  EXPECT_EQ(links->message,
            "\"robot:3\" selects the links of robot 3, but sensor acts on robots: write 3");
}

TEST(FaultsLoader, MalformedSelectors) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "robot_loss"
at = 5
targets = ["leader", "random:9", "random:2x", 2.0]
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 4) << dump(result);
  const Diagnostic* typo = findDiagnostic(result, "faults[0].targets[0]");
  expectAt(result, typo, "test.toml", lineOf(text, "[\"leader\""));
  EXPECT_EQ(typo->message,
            "expected a robot id, \"leaders\", \"followers\", \"all\" or \"random:N\", got "
            "\"leader\"; did you mean \"leaders\"?");
  EXPECT_EQ(findDiagnostic(result, "faults[0].targets[1]")->message,
            "expected \"random:N\" with N in 1..5, got \"random:9\"");
  EXPECT_EQ(findDiagnostic(result, "faults[0].targets[2]")->message,
            "expected \"random:N\" with N in 1..5, got \"random:2x\"");
  EXPECT_EQ(findDiagnostic(result, "faults[0].targets[3]")->message,
            "expected a robot id or a selector string, got float 2");
}

TEST(FaultsLoader, TargetsWhereTheKindTakesNoneOrNeedsSome) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "partition"
at = 5
groups = [[1, 2]]
targets = [3]

[[faults]]
id = "b"
kind = "leader_add"
at = 5

[[faults]]
id = "c"
kind = "actuator"
at = 5
targets = []
gain = 0.5
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 3) << dump(result);
  const Diagnostic* partition = findDiagnostic(result, "faults[0].targets");
  expectAt(result, partition, "test.toml", lineOf(text, "targets = [3]"));
  EXPECT_EQ(partition->message, "partition takes no `targets`: its robots are in `groups`");
  const Diagnostic* add = findDiagnostic(result, "faults[1]");
  expectAt(result, add, "test.toml", lineOf(text, "id = \"b\"") - 1);
  EXPECT_EQ(add->message, "missing required key `targets` (the robots that become leaders)");
  const Diagnostic* empty = findDiagnostic(result, "faults[2].targets");
  expectAt(result, empty, "test.toml", lineOf(text, "targets = []"));
  EXPECT_EQ(empty->message, "expected at least one target; leave `targets` out for every robot");
}

TEST(FaultsLoader, LeaderRemoveMayLeaveOutItsTargetsAByzantineLeaderMayNot) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "leader_remove"
at = 5

[[faults]]
id = "b"
kind = "byzantine_leader"
at = 5
value = [0.1, 0, 0]
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 1) << dump(result);
  const Diagnostic* d = findDiagnostic(result, "faults[1]");
  expectAt(result, d, "test.toml", lineOf(text, "id = \"b\"") - 1);
  EXPECT_EQ(d->message, "missing required key `targets` (the robots that send wrong estimates)");
}

TEST(FaultsLoader, AKeyOfAnotherKindSaysWhichKindItBelongsTo) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "robot_loss"
at = 5
targets = [2]
gain = 0.5
stuck = true
colour = "red"
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 3) << dump(result);
  const Diagnostic* gain = findDiagnostic(result, "faults[0].gain");
  expectAt(result, gain, "test.toml", lineOf(text, "gain = 0.5"));
  EXPECT_EQ(gain->message, "`gain` is a key of kind actuator, not of robot_loss");
  const Diagnostic* stuck = findDiagnostic(result, "faults[0].stuck");
  expectAt(result, stuck, "test.toml", lineOf(text, "stuck = true"));
  EXPECT_EQ(stuck->message, "`stuck` is a key of kinds sensor and actuator, not of robot_loss");
  const Diagnostic* colour = findDiagnostic(result, "faults[0].colour");
  ASSERT_NE(colour, nullptr) << dump(result);
  EXPECT_EQ(colour->message.rfind("unknown key `colour`", 0), 0u) << colour->message;
}

TEST(FaultsLoader, OutOfRangeProbabilities) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "link_dropout"
at = 5
mode = "gilbert_elliott"
p_fail = 1.5
p_recover = -0.1
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 2) << dump(result);
  const Diagnostic* fail = findDiagnostic(result, "faults[0].p_fail");
  expectAt(result, fail, "test.toml", lineOf(text, "p_fail"));
  EXPECT_EQ(fail->message, "must be between 0 and 1, got 1.5");
  const Diagnostic* recover = findDiagnostic(result, "faults[0].p_recover");
  expectAt(result, recover, "test.toml", lineOf(text, "p_recover"));
  EXPECT_EQ(recover->message, "must be between 0 and 1, got -0.1");
}

TEST(FaultsLoader, OutOfRangeActuatorFractionsAndSensorNoise) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "actuator"
at = 5
targets = [2]
gain = 0
top_speed = 1.2

[[faults]]
id = "b"
kind = "sensor"
at = 5
targets = [2]
noise = [0.01, -0.01, 0]
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 3) << dump(result);
  EXPECT_EQ(findDiagnostic(result, "faults[0].gain")->message, "must be > 0 and <= 1, got 0");
  EXPECT_EQ(findDiagnostic(result, "faults[0].top_speed")->message,
            "must be > 0 and <= 1, got 1.2");
  const Diagnostic* noise = findDiagnostic(result, "faults[1].noise");
  expectAt(result, noise, "test.toml", lineOf(text, "noise ="));
  EXPECT_EQ(noise->message, "standard deviations must be >= 0");
}

TEST(FaultsLoader, SensorAndActuatorNeedSomethingToDo) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "sensor"
at = 5
targets = [2]

[[faults]]
id = "b"
kind = "actuator"
at = 5
targets = [2]
wheel = "left"
)");
  const LoadResult result = load(text);
  const Diagnostic* sensor = findDiagnostic(result, "faults[0]");
  expectAt(result, sensor, "test.toml", lineOf(text, "id = \"a\"") - 1);
  EXPECT_EQ(sensor->message,
            "a sensor fault needs at least one of `bias`, `drift`, `noise` or `stuck`");
  const Diagnostic* actuator = findDiagnostic(result, "faults[1]");
  expectAt(result, actuator, "test.toml", lineOf(text, "id = \"b\"") - 1);
  EXPECT_EQ(actuator->message,
            "an actuator fault needs at least one of `stuck`, `gain` or `top_speed`");
}

}  // namespace
}  // namespace formsim::scenarios
