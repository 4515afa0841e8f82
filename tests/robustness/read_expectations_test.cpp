// [[expect]] as the loader reads it: every form, and every problem reported with its line
// (scenarios/src/read_expectations.cpp).
#include <formsim/scenarios/loader.hpp>

#include <gtest/gtest.h>

#include <string>

namespace formsim::scenarios {
namespace {

// Lines 1-22; [[expect]] tables are appended from line 23 on.
constexpr std::string_view kBase = R"([simulation]
duration = 30
[[robots]]
id = 1
role = "leader"
start = [0.0, 0.0, 0.0]
offset = [0.0, 0.3]
[[robots]]
id = 2
start = [0.0, -0.6, 0.0]
offset = [0.0, -0.3]
[[robots]]
id = 3
start = [0.0, -1.2, 0.0]
offset = [0.0, -0.9]
[estimation.graph]
edges = ["1->2", "2->3"]
[[faults]]
id = "lost_leader"
kind = "robot_loss"
at = 10.0
targets = [1]
)";

LoadResult load(std::string_view expect) {
  return loadScenarioText(std::string(kBase) + std::string(expect), "expect.toml");
}

std::string dump(const LoadResult& r) {
  std::string out;
  for (const Diagnostic& d : r.diagnostics) out += d.format() + "\n";
  return out;
}

const Diagnostic* find(const LoadResult& r, std::string_view keyPath, Severity severity = Severity::kError) {
  for (const Diagnostic& d : r.diagnostics)
    if (d.keyPath == keyPath && d.severity == severity) return &d;
  return nullptr;
}

void expectError(const LoadResult& r, std::string_view keyPath, int line, std::string_view says) {
  EXPECT_FALSE(r.ok());
  const Diagnostic* d = find(r, keyPath);
  ASSERT_NE(d, nullptr) << dump(r);
  EXPECT_EQ(d->where.line, line) << d->format();
  EXPECT_NE(d->message.find(says), std::string::npos) << d->format();
  EXPECT_NE(d->format().find("expect.toml:" + std::to_string(line) + ":"), std::string::npos) << d->format();
}

TEST(ReadExpectations, EveryFormLoads) {
  const LoadResult r = load(R"(
[[expect]]
name = "formation holds"
metric = "formation_error_m"
max_below = 0.01
from = 5
to = 25
[[expect]]
metric = "estimation_error_m"
robot = "each"
mean_below = 0.02
[[expect]]
metric = "tracking_error_m"
robot = [2, 3]
recovers_below = 0.03
within = 8
hold = 5
fault = "lost_leader"
[[expect]]
metric = "estimation_error_rad"
robot = 3
max_above = 0.2
fault = "lost_leader"
since = "start"
from = 2
)");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_TRUE(r.diagnostics.empty()) << dump(r);
  const auto& e = r.scenario->expectations;
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].name, "formation holds");
  EXPECT_EQ(e[0].test, ExpectTest::kBelow);
  EXPECT_DOUBLE_EQ(e[0].from, 5.0);
  EXPECT_DOUBLE_EQ(e[0].to, 25.0);
  EXPECT_EQ(e[0].sourceLine, 24);
  EXPECT_EQ(e[1].robots, RobotSelection::kEach);
  EXPECT_EQ(e[1].statistic, ExpectStatistic::kMean);
  EXPECT_EQ(e[1].name, "each robot's estimation_error_m mean <= 0.02 for t in [0, end]");
  EXPECT_EQ(e[2].test, ExpectTest::kRecovery);
  EXPECT_EQ(e[2].robotIds, (std::vector<int>{2, 3}));
  EXPECT_DOUBLE_EQ(e[2].within, 8.0);
  EXPECT_DOUBLE_EQ(e[2].hold, 5.0);
  // A permanent fault's default edge is its start.
  EXPECT_EQ(e[2].edge, FaultEdge::kStart);
  EXPECT_EQ(e[3].test, ExpectTest::kAbove);
  EXPECT_EQ(e[3].robotIds, std::vector<int>{3});
}

TEST(ReadExpectations, RecoveryHoldDefaultsToTheRecoveryTable) {
  const LoadResult r = load(R"(
[recovery]
hold = 3.5
[[expect]]
metric = "formation_error_m"
recovers_below = 0.03
within = 8
fault = "lost_leader"
)");
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_DOUBLE_EQ(r.scenario->expectations[0].hold, 3.5);
}

TEST(ReadExpectations, UnknownKeyHasItsLineAndASuggestion) {
  const LoadResult r = load(R"(
[[expect]]
metric = "formation_error_m"
max_belw = 0.01
)");
  expectError(r, "expect[0].max_belw", 26, "did you mean `max_below`?");
}

TEST(ReadExpectations, UnknownMetricSuggestsTheClosest) {
  const LoadResult r = load(R"(
[[expect]]
metric = "formation_eror_m"
max_below = 0.01
)");
  expectError(r, "expect[0].metric", 25, "formation_error_m");
}

TEST(ReadExpectations, UnknownFaultIdSuggestsAndListsTheFaults) {
  const LoadResult r = load(R"(
[[expect]]
metric = "formation_error_m"
recovers_below = 0.03
within = 8
fault = "lost_leadr"
)");
  expectError(r, "expect[0].fault", 28, "did you mean `lost_leader`?");
}

TEST(ReadExpectations, UnknownRobotListsTheTeam) {
  const LoadResult r = load(R"(
[[expect]]
metric = "estimation_error_m"
robot = 7
max_below = 0.01
)");
  expectError(r, "expect[0].robot", 26, "unknown robot 7; the robots are 1..3");
  const LoadResult list = load(R"(
[[expect]]
metric = "estimation_error_m"
robot = [2, 9]
max_below = 0.01
)");
  expectError(list, "expect[0].robot[1]", 26, "unknown robot 9");
  const LoadResult word = load(R"(
[[expect]]
metric = "estimation_error_m"
robot = "eech"
max_below = 0.01
)");
  expectError(word, "expect[0].robot", 26, "each");
}

TEST(ReadExpectations, BadWindows) {
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
max_below = 0.01
from = 20
to = 10
)"),
              "expect[0].to", 28, "must end after it starts");
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
max_below = 0.01
from = -1
)"),
              "expect[0].from", 27, "between 0 and 1000000000");
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
max_below = 0.01
during = "lost_leader"
from = 3
)"),
              "expect[0].from", 28, "cannot be combined with `during`");
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
recovers_below = 0.01
within = 3
to = 20
fault = "lost_leader"
)"),
              "expect[0].to", 28, "deadline is `within`");
  // A permanent fault has no end.
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
max_below = 0.01
fault = "lost_leader"
since = "end"
)"),
              "expect[0].since", 28, "permanent");
}

TEST(ReadExpectations, AWindowAfterTheRunIsAWarning) {
  const LoadResult r = load(R"(
[[expect]]
metric = "formation_error_m"
max_below = 0.01
from = 40
)");
  ASSERT_TRUE(r.ok()) << dump(r);
  const Diagnostic* d = find(r, "expect[0]", Severity::kWarning);
  ASSERT_NE(d, nullptr) << dump(r);
  EXPECT_EQ(d->where.line, 24);
  EXPECT_NE(d->message.find("will not be judged"), std::string::npos);
}

TEST(ReadExpectations, OneTestPerEntry) {
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
from = 2
)"),
              "expect[0]", 24, "missing the test: one of `max_below`");
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
max_below = 0.01
mean_below = 0.01
)"),
              "expect[0].mean_below", 27, "cannot be combined");
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
max_below = 0.01
within = 3
)"),
              "expect[0].within", 27, "only to `recovers_below`");
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
recovers_below = 0.01
fault = "lost_leader"
)"),
              "expect[0]", 24, "missing required key `within`");
}

TEST(ReadExpectations, FormationErrorIsATeamMetric) {
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
robot = 2
max_below = 0.01
)"),
              "expect[0].robot", 26, "team metric");
}

TEST(ReadExpectations, DuplicateNamesAndEveryProblemAtOnce) {
  const LoadResult r = load(R"(
[[expect]]
name = "a"
metric = "formation_error_m"
max_below = 0.01
[[expect]]
name = "a"
metric = "formation_error_m"
max_below = 0.02
[[expect]]
metric = "no_such_metric"
max_below = -1
)");
  expectError(r, "expect[1].name", 29, "duplicate expectation name \"a\" (already used at line 24)");
  expectError(r, "expect[2].metric", 33, "expected");
  expectError(r, "expect[2].max_below", 34, ">= 0");
}

TEST(ReadExpectations, OverridesReachExpectations) {
  const std::string text = std::string(kBase) + R"(
[[expect]]
metric = "formation_error_m"
max_below = 0.01
)";
  const std::vector<std::string> overrides{"expect.0.max_below=0.5"};
  const LoadResult r = loadScenarioText(text, "expect.toml", overrides);
  ASSERT_TRUE(r.ok()) << dump(r);
  EXPECT_DOUBLE_EQ(r.scenario->expectations[0].threshold, 0.5);
}

TEST(ReadExpectations, CollisionSignalsTotalsAndTheRecoveryWindow) {
  const LoadResult r = load(R"(
[[expect]]
metric = "contacts"
total_below = 0
through_recovery = "lost_leader"
[[expect]]
metric = "contact_time_s"
robot = "each"
total_below = 0.5
[[expect]]
metric = "min_chassis_distance_m"
robot = 2
min_above = 0.05
during = "lost_leader"
)");
  ASSERT_TRUE(r.ok()) << dump(r);
  const auto& e = r.scenario->expectations;
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].collision, CollisionSignal::kContacts);
  EXPECT_EQ(e[0].statistic, ExpectStatistic::kTotal);
  EXPECT_TRUE(e[0].throughRecovery);
  EXPECT_EQ(e[0].fault, "lost_leader");
  EXPECT_EQ(e[0].name, "contacts total <= 0 through lost_leader and its recovery");
  EXPECT_EQ(e[1].collision, CollisionSignal::kContactTime);
  EXPECT_EQ(e[1].robots, RobotSelection::kEach);
  EXPECT_EQ(e[2].collision, CollisionSignal::kMinChassisDistance);
  EXPECT_EQ(e[2].robotIds, std::vector<int>{2});  // a collision signal may watch robots
}

TEST(ReadExpectations, TotalsAreForCountsAndRecoveryIsForErrors) {
  expectError(load(R"(
[[expect]]
metric = "formation_error_m"
total_below = 1
)"),
              "expect[0].total_below", 26, "applies to contacts and contact_time_s, not to formation_error_m");
  expectError(load(R"(
[[expect]]
metric = "min_chassis_distance_m"
total_above = 1
)"),
              "expect[0].total_above", 26, "not to min_chassis_distance_m");
  expectError(load(R"(
[[expect]]
metric = "contacts"
recovers_below = 1
within = 3
fault = "lost_leader"
)"),
              "expect[0].recovers_below", 26, "with `through_recovery`");
}

TEST(ReadExpectations, TheRecoveryWindowTakesNoOtherWindowKey) {
  expectError(load(R"(
[[expect]]
metric = "contacts"
total_below = 0
through_recovery = "lost_leader"
from = 3
)"),
              "expect[0].from", 28, "cannot be combined with `through_recovery`");
  expectError(load(R"(
[[expect]]
metric = "contacts"
max_below = 0
through_recovery = "lost_lader"
)"),
              "expect[0].through_recovery", 27, "did you mean");
}

}  // namespace
}  // namespace formsim::scenarios
