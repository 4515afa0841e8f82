// Choosing a scheme in a scenario ([control] scheme, [control.params]) with located
// errors, and every shipped fault under a scheme other than the default.
#include <formsim/engine/scheme.hpp>
#include <formsim/scenarios/loader.hpp>
#include <formsim/scenarios/session.hpp>

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

namespace formsim::scenarios {
namespace {

using testing::dump;
using testing::findDiagnostic;
using testing::loadText;

TEST(SchemeLoader, TheDefaultIsThePapersSchemeRunByTheEngine) {
  const LoadResult result = loadText(testing::kTwoRobots);
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_EQ(result.scenario->sim.schemeName, "sorensen_ren");
  EXPECT_EQ(result.scenario->sim.scheme, nullptr);
}

TEST(SchemeLoader, ASchemeByNameWithItsParameters) {
  const std::vector<std::string> set{"control.scheme=leader_follower", "control.params.feedforward=0.25"};
  const LoadResult result = loadText(testing::kTwoRobots, set);
  ASSERT_TRUE(result.ok()) << dump(result);
  EXPECT_EQ(result.scenario->sim.schemeName, "leader_follower");
  ASSERT_NE(result.scenario->sim.scheme, nullptr);
  EXPECT_EQ(result.scenario->sim.scheme->name(), "leader_follower");
}

TEST(SchemeLoader, AnUnknownSchemeOrParameterIsLocatedWithAGuess) {
  const std::string text = std::string(testing::kTwoRobots) + "\n[control]\nscheme = \"leader_folower\"\n";
  const LoadResult unknown = loadText(text);
  ASSERT_FALSE(unknown.ok());
  const Diagnostic* d = findDiagnostic(unknown, "control.scheme");
  ASSERT_NE(d, nullptr) << dump(unknown);
  EXPECT_NE(d->message.find("did you mean \"leader_follower\""), std::string::npos) << d->message;
  EXPECT_GT(d->where.line, 0);

  const std::vector<std::string> badKey{"control.scheme=leader_follower", "control.params.gain=1"};
  const LoadResult key = loadText(testing::kTwoRobots, badKey);
  ASSERT_FALSE(key.ok());
  EXPECT_NE(findDiagnostic(key, "control.params.gain"), nullptr) << dump(key);

  const std::vector<std::string> badValue{"control.scheme=leader_follower", "control.params.feedforward=2"};
  const LoadResult value = loadText(testing::kTwoRobots, badValue);
  ASSERT_FALSE(value.ok());
  const Diagnostic* range = findDiagnostic(value, "control.params.feedforward");
  ASSERT_NE(range, nullptr) << dump(value);
  EXPECT_EQ(range->message, "must be between 0 and 1, got 2");

  const std::vector<std::string> paperParams{"control.params.gamma=1"};
  EXPECT_FALSE(loadText(testing::kTwoRobots, paperParams).ok()) << "the paper's scheme takes no [control.params]";
}

// Where the robots end up: what a fault did to the team's motion (the digest would also
// see the topology events a fault on an unused graph still reports).
std::vector<double> finalPoses(const std::string& file, std::vector<std::string> set) {
  OpenResult opened = Session::open(file, set);
  EXPECT_TRUE(opened.ok()) << file;
  if (!opened.ok()) return {};
  opened.session->run();
  EXPECT_TRUE(opened.session->finished());
  EXPECT_FALSE(opened.session->simulation().failure()) << file;
  std::vector<double> poses;
  for (const engine::RobotRecord& r : opened.session->simulation().lastRecord().robots)
    poses.insert(poses.end(), {r.pose.x(), r.pose.y(), r.pose.z()});
  return poses;
}

// Each shipped fault acts on leader_follower: its robots end elsewhere than with the fault
// moved past the end. A fault on the estimation graph alone (delay_large,
// dropout_breaks_tree), which leader_follower does not use, changes nothing: that is its
// meaning for this scheme.
TEST(SchemeLoader, EveryShippedFaultActsOnLeaderFollowerThroughTheGraphItUses) {
  const std::map<std::string, bool> changes{
      {"bursty_loss", true},        {"byzantine_leader", true},  {"delay_large", false},
      {"delay_small", true},        {"dropout_breaks_tree", false}, {"leader_loss_single", true},
      {"leader_loss_two_leaders", true}, {"leader_switch", true}, {"new_member_join", true},
      {"partition", true},          {"random_robot_loss", true}, {"sensor_drift", true},
      {"stuck_wheel", true}};
  for (const auto& entry : std::filesystem::directory_iterator(std::string(FORMSIM_SCENARIO_DIR) + "/faults")) {
    const std::string name = entry.path().stem().string();
    const std::string file = entry.path().string();
    const std::vector<std::string> scheme{"control.scheme=leader_follower", "simulation.duration=40"};
    std::vector<std::string> never = scheme;
    OpenResult probe = Session::open(file, scheme);
    ASSERT_TRUE(probe.ok()) << name;
    for (std::size_t f = 0; f < probe.session->scenario().faults.size(); ++f)
      never.push_back("faults." + std::to_string(f) + ".at=100000");
    const bool changed = finalPoses(file, scheme) != finalPoses(file, never);
    ASSERT_TRUE(changes.count(name)) << "a new fault scenario: say what it does to leader_follower: " << name;
    EXPECT_EQ(changed, changes.at(name)) << name;
  }
}

}  // namespace
}  // namespace formsim::scenarios

namespace formsim::scenarios {
namespace {

// grid100 grown to 200 robots for 5 s: enough (at least two chunks of 64) for the robot passes to be
// split over threads.
std::string digestWith(std::vector<std::string> set) {
  set.insert(set.end(), {"simulation.duration=5", "team.count=200", "formation.columns=20"});
  OpenResult opened = Session::open(std::string(FORMSIM_SCENARIO_DIR) + "/examples/grid100.toml", set);
  EXPECT_TRUE(opened.ok());
  if (!opened.ok()) return {};
  opened.session->run();
  return opened.session->digest();
}

// A baseline gives the same bits for any thread count, as the default scheme does.
TEST(SchemeLoader, ABaselinesRunIsTheSameForAnyThreadCount) {
  for (const char* scheme : {"leader_follower", "reference_broadcast"}) {
    const std::string one = digestWith({std::string("control.scheme=") + scheme, "simulation.threads=1"});
    EXPECT_EQ(digestWith({std::string("control.scheme=") + scheme, "simulation.threads=2"}), one) << scheme;
    EXPECT_EQ(digestWith({std::string("control.scheme=") + scheme, "simulation.threads=3"}), one) << scheme;
    EXPECT_NE(digestWith({"simulation.threads=1"}), one) << "the scheme changed the run";
  }
}

}  // namespace
}  // namespace formsim::scenarios

namespace formsim::scenarios {
namespace {

// The safety layer filters any scheme's commands: on the narrow passage it changes some
// of leader_follower's, and the run stays finite.
TEST(SchemeLoader, TheSafetyLayerFiltersABaselinesCommands) {
  OpenResult opened = Session::open(std::string(FORMSIM_SCENARIO_DIR) + "/safety/narrow_passage.toml",
                                    std::vector<std::string>{"control.scheme=leader_follower", "simulation.duration=30"});
  ASSERT_TRUE(opened.ok());
  opened.session->run();
  ASSERT_FALSE(opened.session->simulation().failure());
  int changed = 0;
  for (int i = 0; i < static_cast<int>(opened.session->scenario().sim.robots.size()); ++i) {
    const auto safety = opened.session->simulation().safetySummary(i);
    ASSERT_TRUE(safety.has_value());
    changed += static_cast<int>(safety->changedSamples);
  }
  EXPECT_GT(changed, 0);
}

}  // namespace
}  // namespace formsim::scenarios
