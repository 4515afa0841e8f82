// --set key.path=value: applied before checking, so overridden values are checked like any.
#include <formsim/scenarios/loader.hpp>

#include "test_support.hpp"

#include <gtest/gtest.h>

namespace formsim::scenarios {
namespace {

using testing::dump;
using testing::findDiagnostic;
using testing::loadText;

LoadResult withOverrides(std::vector<std::string> overrides) {
  return loadText(testing::kTwoRobots, overrides);
}

TEST(Overrides, SetAValue) {
  const LoadResult result = withOverrides({"simulation.duration=12", "control.k = 0.25"});
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_DOUBLE_EQ(result.scenario->sim.duration, 12.0);
  EXPECT_EQ(result.scenario->sim.controlGraph.edgeCount(), 0u);
  EXPECT_EQ(result.scenario->overrides,
            (std::vector<std::string>{"simulation.duration=12", "control.k = 0.25"}));
}

TEST(Overrides, IndexIntoRobotsAndTakeBareWordsAsStrings) {
  const LoadResult result = withOverrides({"robots.1.role=leader", "robots.0.start=[1, 2, 0.5]"});
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_EQ(result.scenario->sim.robots[1].role, engine::Role::kLeader);
  EXPECT_EQ(result.scenario->sim.robots[0].startPose, Eigen::Vector3d(1, 2, 0.5));
}

TEST(Overrides, ReplaceAnArrayElement) {
  const LoadResult result = withOverrides({"estimation.graph.edges.0=2->1"});
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_TRUE(result.scenario->sim.estimationGraph.hasEdge(1, 0));
  EXPECT_FALSE(result.scenario->sim.estimationGraph.hasEdge(0, 1));
}

TEST(Overrides, CreateMissingTables) {
  const LoadResult result = withOverrides({"control.graph.topology=complete"});
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_EQ(result.scenario->sim.controlGraph.edgeCount(), 2u);
}

TEST(Overrides, AnIndexOneBeyondTheEndAppends) {
  const LoadResult result =
      withOverrides({"robots.2={ id = 3, start = [1, 0, 0], offset = [0, -0.9] }"});
  ASSERT_TRUE(result.ok()) << dump(result);
  ASSERT_EQ(result.scenario->sim.robots.size(), 3u);
  EXPECT_EQ(result.scenario->sim.robots[2].id, 3);
}

// The same entry key by key: the first key at the new index starts the entry.
TEST(Overrides, AnIndexOneBeyondTheEndStartsAnEntryThatLaterKeysFill) {
  const LoadResult result =
      withOverrides({"robots.2.id=3", "robots.2.start=[1, 0, 0]", "robots.2.offset=[0, -0.9]"});
  ASSERT_TRUE(result.ok()) << dump(result);
  ASSERT_EQ(result.scenario->sim.robots.size(), 3u);
  EXPECT_EQ(result.scenario->sim.robots[2].id, 3);
  EXPECT_EQ(result.scenario->sim.robots[2].startPose, Eigen::Vector3d(1, 0, 0));
  // Two beyond the end is still a mistake.
  EXPECT_FALSE(withOverrides({"robots.3.id=4"}).ok());
}

TEST(Overrides, TextThatIsNotTomlIsAString) {
  const LoadResult result = withOverrides({"trajectory.start=[1, 2"});
  const Diagnostic* d = findDiagnostic(result, "trajectory.start");
  ASSERT_NE(d, nullptr) << dump(result);
  EXPECT_EQ(d->message, "expected [x, y], got string \"[1, 2\"");
}

TEST(Overrides, OverriddenValuesAreCheckedAndReportedAsSet) {
  const LoadResult result = withOverrides({"simulation.duration=-3"});
  EXPECT_FALSE(result.ok());
  const Diagnostic* d = findDiagnostic(result, "simulation.duration");
  ASSERT_NE(d, nullptr) << dump(result);
  EXPECT_EQ(d->where.file, "--set");
  EXPECT_EQ(d->message, "must be > 0, got -3");
  // The message names the very argument the value came from.
  EXPECT_EQ(d->where.argument, "simulation.duration=-3");
  EXPECT_EQ(d->format(), "--set simulation.duration=-3: error: simulation.duration: must be > 0, got -3");
}

TEST(Overrides, NewKeysMeetTheUnknownKeyCheck) {
  const LoadResult result = withOverrides({"simulation.durration=5"});
  const Diagnostic* d = findDiagnostic(result, "simulation.durration");
  ASSERT_NE(d, nullptr) << dump(result);
  EXPECT_EQ(d->where.file, "--set");
  EXPECT_EQ(d->message, "unknown key `durration`; did you mean `duration`?");
}

TEST(Overrides, SettingIntoANonTableIsAnError) {
  const LoadResult result = withOverrides({"robots.0.start.x=1"});
  EXPECT_FALSE(result.ok());
  const Diagnostic* d = findDiagnostic(result, "robots.0.start.x");
  ASSERT_NE(d, nullptr) << dump(result);
  EXPECT_EQ(d->where.file, "--set");
  EXPECT_EQ(d->message, "`robots.0.start` is an array: expected an index, got `x`");

  const LoadResult scalar = withOverrides({"simulation.seed=3", "simulation.seed.value=4"});
  const Diagnostic* e = findDiagnostic(scalar, "simulation.seed.value");
  ASSERT_NE(e, nullptr) << dump(scalar);
  EXPECT_EQ(e->message,
            "cannot set `simulation.seed.value`: `simulation.seed` is integer 3, not a table or an "
            "array");
}

TEST(Overrides, IndexOutOfRangeIsAnError) {
  const LoadResult result = withOverrides({"robots.5.role=leader"});
  const Diagnostic* d = findDiagnostic(result, "robots.5");
  ASSERT_NE(d, nullptr) << dump(result);
  EXPECT_EQ(d->message, "the scenario has no robot 5: `robots` has 2 entries");
}

TEST(Overrides, AnEntryOfAMissingArrayIsNamed) {
  // `faults.0.delay` on a scenario without [[faults]]: no fault 0, said as such, and no
  // table "0" left for the loader to report as the wrong type.
  const LoadResult result = withOverrides({"faults.0.delay=0.3"});
  EXPECT_FALSE(result.ok());
  ASSERT_EQ(testing::count(result, Severity::kError), 1) << dump(result);
  const Diagnostic* d = findDiagnostic(result, "faults.0");
  ASSERT_NE(d, nullptr) << dump(result);
  EXPECT_EQ(d->where.file, "--set");
  EXPECT_EQ(d->message, "the scenario has no fault 0: it has no `faults` at all");

  const LoadResult nested = withOverrides({"world.walls.2.thickness=0.1"});
  const Diagnostic* w = findDiagnostic(nested, "world.walls.2");
  ASSERT_NE(w, nullptr) << dump(nested);
  EXPECT_EQ(w->message, "the scenario has no wall 2: it has no `world.walls` at all");
}

TEST(Overrides, IndexZeroOfAMissingArrayCreatesIt) {
  // As an index equal to an array's length appends, index 0 of none makes the array.
  const LoadResult result = withOverrides(
      {"faults.0={ id = \"cut\", kind = \"link_dropout\", at = 1.0, duration = 2.0 }"});
  ASSERT_TRUE(result.ok()) << dump(result);
  ASSERT_EQ(result.scenario->faults.size(), 1u);
  EXPECT_EQ(result.scenario->faults[0].id, "cut");
}

TEST(Overrides, MalformedOverrideIsAnError) {
  const LoadResult result = withOverrides({"no_equals_sign", "a..b=1"});
  ASSERT_EQ(testing::count(result, Severity::kError), 2) << dump(result);
  EXPECT_EQ(result.diagnostics[0].where.file, "--set");
  EXPECT_EQ(result.diagnostics[0].message, "expected key.path=value, got \"no_equals_sign\"");
}

TEST(Overrides, FileProblemsComeBeforeOverrideProblems) {
  const LoadResult result =
      loadText("[simulation]\nduration = -1\n" + std::string(testing::kTwoRobots),
               std::vector<std::string>{"simulation.seed=-2"});
  ASSERT_EQ(result.diagnostics.size(), 2u) << dump(result);
  EXPECT_EQ(result.diagnostics[0].where.file, "test.toml");
  EXPECT_EQ(result.diagnostics[1].where.file, "--set");
}

}  // namespace
}  // namespace formsim::scenarios
