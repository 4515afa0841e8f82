// [[faults]] as the loader reads them, kind by kind (partitions, leader switches, joins,
// delays, Byzantine values, [recovery]), and the warnings about faults that cannot act as
// written.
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

TEST(FaultsLoader, APartitionRobotInTwoGroups) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "partition"
at = 5
groups = [[1, 2],
          [2, 3],
          []]
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 2) << dump(result);
  const Diagnostic* twice = findDiagnostic(result, "faults[0].groups[1][0]");
  expectAt(result, twice, "test.toml", lineOf(text, "[2, 3]"));
  EXPECT_EQ(twice->message,
            "robot 2 is in two groups (already in faults[0].groups[0]); a robot belongs to at most "
            "one");
  const Diagnostic* empty = findDiagnostic(result, "faults[0].groups[2]");
  expectAt(result, empty, "test.toml", lineOf(text, "[]]"));
  EXPECT_EQ(empty->message, "a group needs at least one robot");
}

TEST(FaultsLoader, APartitionThatCutsNothingIsAWarning) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "partition"
at = 5
groups = [[1, 2, 3, 4, 5]]
)");
  const LoadResult result = load(text);
  ASSERT_TRUE(result.ok()) << dump(result);
  const Diagnostic* d = expectOne(result, text, "faults[0].groups", "groups =", Severity::kWarning);
  EXPECT_EQ(d->message, "every robot is in one group, so the partition cuts no link");
}

TEST(FaultsLoader, LeaderSwitchToItself) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "leader_switch"
at = 5
from = 1
to = 1
)");
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults[0].to", "to = 1");
  EXPECT_EQ(d->message, "leadership must move to another robot: `from` and `to` are both 1");
}

TEST(FaultsLoader, LeaderSwitchNeedsKnownRobots) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "leader_switch"
at = 5
to = 6
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 2) << dump(result);
  EXPECT_EQ(findDiagnostic(result, "faults[0]")->message, "missing required key `from`");
  const Diagnostic* to = findDiagnostic(result, "faults[0].to");
  expectAt(result, to, "test.toml", lineOf(text, "to = 6"));
  EXPECT_EQ(to->message, "unknown robot id 6 (robots are 1..5)");
}

TEST(FaultsLoader, RobotJoinOfAnActiveRobot) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "robot_join"
at = 5
targets = [5, 2]

[[faults]]
id = "b"
kind = "robot_join"
at = 5
targets = ["followers", "random:2", "random:1", "all"]
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 3) << dump(result);
  const Diagnostic* active = findDiagnostic(result, "faults[0].targets[1]");
  expectAt(result, active, "test.toml", lineOf(text, "[5, 2]"));
  EXPECT_EQ(active->message,
            "robot 2 is active from the start; a joining robot needs `active = false` in its "
            "[[robots]] entry");
  // "followers" are robots already there; only robot 5 can be drawn to join.
  const Diagnostic* selector = findDiagnostic(result, "faults[1].targets[0]");
  expectAt(result, selector, "test.toml", lineOf(text, "\"followers\""));
  EXPECT_EQ(selector->message,
            "robot_join takes robot ids, \"random:N\" or \"all\" (of the robots with `active = "
            "false`), got \"followers\"");
  const Diagnostic* tooMany = findDiagnostic(result, "faults[1].targets[1]");
  ASSERT_NE(tooMany, nullptr) << dump(result);
  EXPECT_EQ(tooMany->message,
            "expected \"random:N\" with N in 1..1 (the robots with `active = false`), got "
            "\"random:2\"");
  EXPECT_EQ(findDiagnostic(result, "faults[1].targets[2]"), nullptr) << dump(result);
}

TEST(FaultsLoader, RandomJoinNeedsAnInactiveRobot) {
  const std::string text = std::string(testing::kTwoRobots) + R"(
[[faults]]
id = "a"
kind = "robot_join"
at = 5
targets = ["random:1"]
)";
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults[0].targets[0]", "random:1");
  EXPECT_EQ(d->message, "\"random:1\" joins robots with `active = false`, and there are none");
}

TEST(FaultsLoader, JitterUnderOneSampleAddsNoDelay) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "comm_delay"
at = 5
delay = 0.1
jitter = 0.03
)");
  const LoadResult result = load(text);
  ASSERT_TRUE(result.ok()) << dump(result);
  const Diagnostic* d = expectOne(result, text, "faults[0].jitter", "jitter =", Severity::kWarning);
  EXPECT_EQ(d->message, "is less than one controller sample (T = 0.05 s): it adds no delay");
}

TEST(FaultsLoader, MissingByzantineValue) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "byzantine_leader"
at = 5
targets = [1]
mode = "ramp"
)");
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults[0]", "[[faults]]");
  EXPECT_EQ(d->message, "missing required key `value`");
}

TEST(FaultsLoader, ByzantineNoiseNeedsNonNegativeDeviations) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "byzantine_leader"
at = 5
targets = [1]
mode = "noise"
value = [0.1, -0.1, 0]
)");
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults[0].value", "value =");
  EXPECT_EQ(d->message,
            "with mode = \"noise\" the values are standard deviations and must be >= 0");
}

TEST(FaultsLoader, DelayLongerThanTheMessageHistory) {
  const std::string text = withTeam(R"([[faults]]
id = "a"
kind = "comm_delay"
at = 5
delay = 40
jitter = 20
)");
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults[0].delay", "delay = 40");
  EXPECT_EQ(d->message,
            "delay + jitter is 1200 controller samples (T = 0.05 s); at most 1000 are kept");
}

TEST(FaultsLoader, BadRecoveryMetric) {
  const std::string text = withTeam(R"([recovery]
metric = "formation_eror_m"
threshold = 0
hold = -1

[[faults]]
id = "a"
kind = "robot_loss"
at = 5
targets = [4]
)");
  const LoadResult result = load(text);
  EXPECT_EQ(testing::count(result, Severity::kError), 3) << dump(result);
  const Diagnostic* metric = findDiagnostic(result, "recovery.metric");
  expectAt(result, metric, "test.toml", lineOf(text, "metric ="));
  EXPECT_EQ(
      metric->message,
      "expected one of \"formation_error_m\", \"estimation_error_m\", \"estimation_error_rad\" "
      "or \"tracking_error_m\", got \"formation_eror_m\"; did you mean \"formation_error_m\"?");
  EXPECT_EQ(findDiagnostic(result, "recovery.threshold")->message, "must be > 0, got 0");
  EXPECT_EQ(findDiagnostic(result, "recovery.hold")->message, "must be between 0 and 1000000000, got -1");
}

TEST(FaultsLoader, RecoveryDefaultsAndValues) {
  const LoadResult defaults =
      load(withTeam("[[faults]]\nid = \"a\"\nkind = \"robot_loss\"\nat = 5\ntargets = [4]\n"));
  ASSERT_TRUE(defaults.ok()) << dump(defaults);
  EXPECT_EQ(defaults.scenario->recovery.metric, "formation_error_m");
  EXPECT_DOUBLE_EQ(defaults.scenario->recovery.threshold, 0.02);
  EXPECT_DOUBLE_EQ(defaults.scenario->recovery.holdTime, 2.0);
  const LoadResult set =
      load(withTeam("[recovery]\nmetric = \"tracking_error_m\"\nthreshold = 0.05\nhold = 0\n"
                    "[[faults]]\nid = \"a\"\nkind = \"robot_loss\"\nat = 5\ntargets = [4]\n"));
  ASSERT_TRUE(set.ok()) << dump(set);
  EXPECT_TRUE(set.diagnostics.empty()) << dump(set);
  EXPECT_EQ(set.scenario->recovery.metric, "tracking_error_m");
  EXPECT_DOUBLE_EQ(set.scenario->recovery.threshold, 0.05);
  EXPECT_DOUBLE_EQ(set.scenario->recovery.holdTime, 0.0);
}

TEST(FaultsLoader, RecoveryWithoutFaultsIsAWarning) {
  const std::string text = withTeam("[recovery]\nthreshold = 0.01\n");
  const LoadResult result = load(text);
  ASSERT_TRUE(result.ok()) << dump(result);
  const Diagnostic* d = expectOne(result, text, "recovery", "[recovery]", Severity::kWarning);
  EXPECT_EQ(d->message, "has no effect without [[faults]]: recovery is judged around faults");
}

TEST(FaultsLoader, FaultsWrittenAsATable) {
  const std::string text = withTeam("[faults]\nid = \"a\"\n");
  const LoadResult result = load(text);
  const Diagnostic* d = expectOne(result, text, "faults", "[faults]");
  EXPECT_EQ(d->message,
            "expected an array of tables (one [[faults]] entry per fault), got a table");
}

TEST(FaultsLoader, WarningsAboutFaultsThatCannotActAsWritten) {
  const std::string text = withTeam(R"([[faults]]
id = "late"
kind = "robot_loss"
at = 45
targets = [4]

[[faults]]
id = "never_there"
kind = "robot_loss"
at = 5
targets = [5]

[[faults]]
id = "no_leader"
kind = "leader_remove"
at = 5
targets = [2]

[[faults]]
id = "liar"
kind = "byzantine_leader"
at = 5
targets = [3]
value = [0.1, 0, 0]

[[faults]]
id = "window"
kind = "link_dropout"
at = 5
probability = 0.3

[[faults]]
id = "instant"
kind = "comm_delay"
at = 5
delay = 0.01
)");
  const LoadResult result = load(text);
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_EQ(testing::count(result, Severity::kWarning), 6) << dump(result);
  const Diagnostic* late = findDiagnostic(result, "faults[0].at", Severity::kWarning);
  expectAt(result, late, "test.toml", lineOf(text, "at = 45"));
  EXPECT_EQ(late->message,
            "the start, 45 s, is not before the end of the run (simulation.duration = 30 s): the "
            "fault never happens");
  const Diagnostic* inactive = findDiagnostic(result, "faults[1].targets[0]", Severity::kWarning);
  expectAt(result, inactive, "test.toml", lineOf(text, "targets = [5]"));
  EXPECT_EQ(inactive->message,
            "robot 5 has `active = false` and no robot_join brings it in: the fault has no effect "
            "on it");
  const Diagnostic* remove = findDiagnostic(result, "faults[2].targets[0]", Severity::kWarning);
  expectAt(result, remove, "test.toml", lineOf(text, "targets = [2]"));
  EXPECT_EQ(remove->message,
            "robot 2 is not a leader at t = 0, and no leader_add or leader_switch makes it one: "
            "there is no leadership to remove");
  const Diagnostic* liar = findDiagnostic(result, "faults[3].targets[0]", Severity::kWarning);
  expectAt(result, liar, "test.toml", lineOf(text, "targets = [3]"));
  EXPECT_NE(liar->message.find("it is a byzantine follower"), std::string::npos) << liar->message;
  const Diagnostic* window = findDiagnostic(result, "faults[4].probability", Severity::kWarning);
  expectAt(result, window, "test.toml", lineOf(text, "probability = 0.3"));
  EXPECT_EQ(window->message, "has no effect unless mode = \"bernoulli\"");
  const Diagnostic* instant = findDiagnostic(result, "faults[5].delay", Severity::kWarning);
  expectAt(result, instant, "test.toml", lineOf(text, "delay = 0.01"));
  EXPECT_EQ(instant->message,
            "delay and jitter come to 0 controller samples (T = 0.05 s): the fault has no effect");
}

TEST(FaultsLoader, OtherFaultsCanMakeTheTargetsValid) {
  // Robot 5 joins before it is lost; robot 2 is made a leader before it lies and loses it.
  const std::string text = withTeam(R"([[faults]]
id = "join"
kind = "robot_join"
at = 5
targets = [5]

[[faults]]
id = "lost"
kind = "robot_loss"
at = 10
targets = [5]

[[faults]]
id = "promote"
kind = "leader_add"
at = 5
targets = [2]

[[faults]]
id = "liar"
kind = "byzantine_leader"
at = 10
duration = 5
targets = [2]
mode = "bias"
value = [0.1, 0, 0]

[[faults]]
id = "demote"
kind = "leader_remove"
at = 20
targets = [2]
)");
  const LoadResult result = load(text);
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_TRUE(result.diagnostics.empty()) << dump(result);
}

TEST(FaultsLoader, ARandomJoinMayBringInAnyInactiveRobot) {
  const std::string text = withTeam(R"([[faults]]
id = "join"
kind = "robot_join"
at = 5
targets = ["random:1"]

[[faults]]
id = "lost"
kind = "robot_loss"
at = 10
targets = [5]
)");
  const LoadResult result = load(text);
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_TRUE(result.diagnostics.empty()) << dump(result);
}

TEST(FaultsLoader, SensorFaultWithTruePoseIsAWarning) {
  const std::string text = withTeam(R"([control]
pose = "truth"

[[faults]]
id = "drift"
kind = "sensor"
at = 5
targets = [2]
drift = [0.005, 0, 0]
)");
  const LoadResult result = load(text);
  ASSERT_TRUE(result.ok()) << dump(result);
  const Diagnostic* d = expectOne(result, text, "faults[0]", "[[faults]]", Severity::kWarning);
  EXPECT_EQ(
      d->message,
      "a sensor fault acts on odometry, and control.pose = \"truth\": the fault has no effect");
}

// One fault of every kind, each with its keys set away from their defaults.

}  // namespace
}  // namespace formsim::scenarios
