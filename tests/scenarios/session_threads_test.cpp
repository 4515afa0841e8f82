// simulation.threads changes how a step is computed, never what: a run's digest (every
// recorded row and event) must be the same for every thread count. The teams are large
// enough (320 robots) that every per-robot phase is split into several tasks, and above
// the estimator's stability check (300 robots), whose eigenvalues would take most of the time.
#include <formsim/scenarios/session.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace formsim::scenarios {
namespace {

std::string shippedText(const std::string& relative) {
  std::ifstream in(std::string(FORMSIM_SCENARIO_DIR) + "/" + relative);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// grid100 grown to 320 robots (20 x 16), short, every sample recorded.
const std::vector<std::string> kGrid320 = {"team.count=320",
                                           "formation.columns=20",
                                           "team.leaders=[1, 20, 301, 320]",
                                           "world.bounds=[[-20.0, -20.0], [20.0, 20.0]]",
                                           "simulation.duration=2.5",
                                           "output.record_every=1"};

std::string digestWith(const std::string& text, int threads, std::vector<std::string> overrides) {
  overrides.push_back("simulation.threads=" + std::to_string(threads));
  OpenResult opened = Session::fromText(text, "threads.toml", overrides);
  if (!opened.ok()) {
    std::string problems;
    for (const Diagnostic& d : opened.diagnostics) problems += d.format() + "\n";
    ADD_FAILURE() << problems;
    return {};
  }
  EXPECT_EQ(opened.session->simulation().def().threads, threads);
  opened.session->run();
  EXPECT_TRUE(opened.session->finished());
  EXPECT_FALSE(opened.session->simulation().failure().has_value());
  return opened.session->digest();
}

void expectSameDigestForEveryThreadCount(const std::string& text, const std::vector<std::string>& overrides) {
  const std::string one = digestWith(text, 1, overrides);
  ASSERT_FALSE(one.empty());
  for (int threads : {2, 3, 7}) {
    SCOPED_TRACE("threads = " + std::to_string(threads));
    EXPECT_EQ(digestWith(text, threads, overrides), one);
  }
}

TEST(SessionThreads, ShippedGridHasOneDigestForEveryThreadCount) {
  expectSameDigestForEveryThreadCount(shippedText("examples/grid100.toml"), kGrid320);
}

// The drive trains are solved sixteen robots to a batch, and their loop is split over the
// threads (the crew of thread_crew.hpp through the physics steps) only from 128 batches
// on: 2,200 robots (50 x 44, 138 batches) for half a second.
TEST(SessionThreads, DriveTrainsSplitOverThreadsHaveOneDigest) {
  expectSameDigestForEveryThreadCount(shippedText("examples/grid100.toml"),
                                      {"team.count=2200", "formation.columns=50", "team.leaders=[1, 50, 2151, 2200]",
                                       "world.bounds=[[-40.0, -40.0], [40.0, 40.0]]", "simulation.duration=0.5",
                                       "output.record_every=1"});
}

// Faults that draw from random streams (sensor noise, Bernoulli loss) and change the team
// while it runs (a robot lost, a wheel weakened, a leader switched).
TEST(SessionThreads, FaultsHaveOneDigestForEveryThreadCount) {
  const std::string faults = R"(
[[faults]]
id = "noisy"
kind = "sensor"
at = 0.5
targets = [3, 77, 300]
drift = [0.01, 0.0, 0.002]
noise = [0.002, 0.002, 0.001]

[[faults]]
id = "lossy"
kind = "link_dropout"
at = 0.5
targets = ["robot:17", "robot:230"]
mode = "bernoulli"
probability = 0.5

[[faults]]
id = "lost"
kind = "robot_loss"
at = 1.0
targets = [100]

[[faults]]
id = "weak"
kind = "actuator"
at = 1.0
targets = [150]
wheel = "left"
gain = 0.5

[[faults]]
id = "switch"
kind = "leader_switch"
at = 1.5
from = 1
to = 2
)";
  expectSameDigestForEveryThreadCount(shippedText("examples/grid100.toml") + faults, kGrid320);
}

// Robots on their own clocks keep per-robot state between samples (clocks, motors with
// latency, messages in continuous time): the record and the drive train run in parallel.
TEST(SessionThreads, RobotClocksHaveOneDigestForEveryThreadCount) {
  const std::string execution = R"(
[execution.clock]
skew_ppm = { distribution = "normal", mean = 0.0, std = 30.0 }
phase = { distribution = "uniform", min = 0.0, max = 1.0 }
jitter = { distribution = "lognormal", min = 0.0, median = 0.001, sigma = 0.8 }

[execution.messages]
latency = { distribution = "lognormal", min = 0.002, median = 0.006, sigma = 0.7 }

[execution.encoders]
wheel_diameter_error = { distribution = "normal", mean = 0.0, std = 0.001 }

[execution.motors]
command_latency = 0.03
max_acceleration = 0.3
)";
  expectSameDigestForEveryThreadCount(shippedText("examples/grid100.toml") + execution, kGrid320);
}

// The safety layer (one barrier QP per robot, sensing every body) and its contact
// accounting, on the 320-robot grid.
TEST(SessionThreads, TheSafetyLayerHasOneDigestForEveryThreadCount) {
  std::vector<std::string> overrides = kGrid320;
  overrides.push_back("control.safety.enabled=true");
  expectSameDigestForEveryThreadCount(shippedText("examples/grid100.toml"), overrides);
}

}  // namespace
}  // namespace formsim::scenarios
