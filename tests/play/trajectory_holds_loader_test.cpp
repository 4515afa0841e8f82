// [[trajectory.holds]] as the loader reads them (scenarios/src/read_trajectory.cpp): the
// form in which a live run's reference drags are saved.
#include <formsim/scenarios/loader.hpp>

#include <gtest/gtest.h>

namespace formsim::play {
namespace {

const char* kBase = R"(
[simulation]
duration = 5.0

[trajectory]
kind = "line"
speed = 0.1

[[robots]]
id = 1
role = "leader"
offset = [0.0, 0.0]
start = [-0.15, 0.0, 0.0]
)";

TEST(TrajectoryHolds, AreRead) {
  const std::string text = std::string(kBase) + R"(
[[trajectory.holds]]
at = 1.25
position = [0.5, -0.5]
theta = 0.3

[[trajectory.holds]]
at = 2.0
release = true
)";
  const scenarios::LoadResult r = scenarios::loadScenarioText(text, "holds.toml");
  for (const auto& d : r.diagnostics) ADD_FAILURE() << d.format();
  ASSERT_TRUE(r.ok());
  const auto& holds = r.scenario->sim.trajectory.holds;
  ASSERT_EQ(holds.size(), 2u);
  EXPECT_DOUBLE_EQ(holds[0].t, 1.25);
  EXPECT_EQ(holds[0].position, engine::Vec2(0.5, -0.5));
  EXPECT_DOUBLE_EQ(holds[0].theta, 0.3);
  EXPECT_FALSE(holds[0].release);
  EXPECT_TRUE(holds[1].release);
}

TEST(TrajectoryHolds, ProblemsAreLocated) {
  const std::string text = std::string(kBase) + R"(
[[trajectory.holds]]
at = -1
position = [0.5, -0.5]

[[trajectory.holds]]
at = 2.0

[[trajectory.holds]]
at = 3.0
release = true
position = [1, 1]
speed = 3
)";
  const scenarios::LoadResult r = scenarios::loadScenarioText(text, "holds.toml");
  ASSERT_FALSE(r.ok());
  std::string all;
  for (const auto& d : r.diagnostics) all += d.format() + "\n";
  EXPECT_NE(all.find("trajectory.holds[0].at"), std::string::npos) << all;
  EXPECT_NE(all.find("trajectory.holds[1]"), std::string::npos) << all;
  EXPECT_NE(all.find("position"), std::string::npos) << all;
  EXPECT_NE(all.find("trajectory.holds[2].speed"), std::string::npos) << all;  // unknown key
  EXPECT_NE(all.find("holds.toml:"), std::string::npos) << all;
}

}  // namespace
}  // namespace formsim::play
