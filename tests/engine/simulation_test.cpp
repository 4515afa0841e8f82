// Whole runs: the paper's case 1, determinism, events, and the seams.
#include "test_scenes.hpp"

#include <formsim/engine/simulation.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using namespace formsim::engine;

namespace {

// A SampleHook that runs a function at the start of every sample.
template <typename F>
class Hook : public SampleHook {
 public:
  explicit Hook(F f) : f_(std::move(f)) {}
  void beforeSample(Simulation& sim) override { f_(sim); }

 private:
  F f_;
};

std::string hex(std::uint64_t v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "0x%016llxULL", static_cast<unsigned long long>(v));
  return buffer;
}

}  // namespace

TEST(Simulation, DefinitionsOfTheTestScenesAreValid) {
  EXPECT_TRUE(validate(testscenes::paperCase1()).empty());
  // validate() names what is wrong.
  SimulationDef bad = testscenes::paperCase1();
  bad.gamma = 0.0;
  bad.robots[2].alpha = -1.0;
  bad.robots[3].id = bad.robots[0].id;
  const auto problems = validate(bad);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("gamma"), std::string::npos);
  EXPECT_NE(problems[1].find("robot 3: alpha"), std::string::npos);
  EXPECT_NE(problems[2].find("duplicate id"), std::string::npos);
}

TEST(Simulation, PaperCase1SettlesToCentimetreFormationAndEstimation) {
  // One leader and three intelligent followers on the paper's circle, odometry pose, for
  // 60 s (1200 samples): the formation error settles at <= 1 cm and every follower's
  // estimation error is under 1 cm from 5 s on.
  Simulation sim(testscenes::paperCase1());
  EXPECT_EQ(sim.def().totalSamples(), 1200);
  double worstFollowerEstimationAfter5s = 0.0;
  double worstFormationAfter10s = 0.0;
  while (sim.advance()) {
    const SampleRecord& rec = sim.lastRecord();
    if (rec.t >= 5.0) {
      for (int i = 1; i < 4; ++i)
        worstFollowerEstimationAfter5s = std::max(worstFollowerEstimationAfter5s, rec.robots[i].estimationError);
    }
    if (rec.t >= 10.0) worstFormationAfter10s = std::max(worstFormationAfter10s, rec.team.formationError);
    // The team metrics of docs/spec.md, section 6: the worst robot and the mean pair error.
    double worst = 0.0, pairs = 0.0;
    const auto offsets = testscenes::boxOffsets();
    for (int i = 0; i < 4; ++i) {
      worst = std::max(worst, rec.robots[i].estimationError);
      for (int j = i + 1; j < 4; ++j)
        pairs += std::abs((rec.robots[i].handPoint - rec.robots[j].handPoint).norm() - (offsets[i] - offsets[j]).norm());
    }
    ASSERT_DOUBLE_EQ(rec.team.estimationError, worst);
    ASSERT_NEAR(rec.team.formationError, pairs / 6, 1e-15);
  }
  EXPECT_EQ(sim.sample(), 1200);
  EXPECT_NEAR(sim.time(), 60.0, 1e-9);
  const MetricSummary formation = sim.teamSummary(Metric::kFormationError);
  EXPECT_LE(formation.settledMean, 0.01);
  EXPECT_LE(worstFormationAfter10s, 0.02);
  EXPECT_LT(worstFollowerEstimationAfter5s, 0.01);
  EXPECT_EQ(formation.samples, 1200);
  // The leader itself tracks xi_d to well under a millimetre.
  EXPECT_LT(sim.robotSummary(0, Metric::kEstimationError).settledMax, 1e-3);
  std::printf("case 1: formation settled mean %.6f m, max after 10 s %.6f m, follower estimation after 5 s %.6f m\n",
              formation.settledMean, worstFormationAfter10s, worstFollowerEstimationAfter5s);
}

TEST(Simulation, TwoRunsAreBitIdentical) {
  Simulation a(testscenes::paperCase1()), b(testscenes::paperCase1());
  while (a.advance()) {
    ASSERT_TRUE(b.advance());
    const auto da = testscenes::allDoubles(a.lastRecord());
    const auto db = testscenes::allDoubles(b.lastRecord());
    ASSERT_EQ(da.size(), db.size());
    for (std::size_t k = 0; k < da.size(); ++k)
      ASSERT_EQ(da[k], db[k]) << "sample " << a.sample() << " value " << k;
  }
  EXPECT_FALSE(b.advance());
}

// The digest of case 1: FNV-1a over the bytes of every robot's true pose and estimate at
// every one of the 1200 samples. It is tied to Box2D 2.4.1 (float) and to this compiler's
// floating point (GCC 12.2, x86-64 SSE2, no fast-math), and to the engine's arithmetic:
// any change to the drive train, the estimator or the controller changes it.
constexpr std::uint64_t kCase1Digest = 0xdbf143aaab8d7a78ULL;

TEST(Simulation, GoldenDigestOfCase1) {
  Simulation sim(testscenes::paperCase1());
  testscenes::Fnv1a hash;
  while (sim.advance()) testscenes::hashPosesAndEstimates(sim.lastRecord(), hash);
  EXPECT_EQ(hash.value(), kCase1Digest)
      << "The case-1 digest changed to " << hex(hash.value())
      << ". If the change is intended (a new Box2D, compiler or a deliberate change to the "
         "engine's arithmetic) and TwoRunsAreBitIdentical still passes, regenerate by copying "
         "that value into kCase1Digest in tests/engine/simulation_test.cpp.";
}

TEST(Simulation, TopologyEventAtSampleZero) {
  Simulation sim(testscenes::paperCase1());
  sim.advance();
  const auto events = sim.takeEvents();
  ASSERT_EQ(events.size(), 1u);
  const SimEvent& e = events[0];
  EXPECT_EQ(e.kind, EventKind::kTopology);
  EXPECT_EQ(e.sample, 0);
  EXPECT_EQ(e.t, 0.0);
  EXPECT_TRUE(e.spanningTree);
  EXPECT_TRUE(e.robotIds.empty());
  EXPECT_EQ(e.leaderIds, std::vector<int>{1});
  EXPECT_EQ(e.estimationEdges, 5);
  EXPECT_EQ(e.controlEdges, 8);
  // No change, no event.
  sim.advance();
  EXPECT_TRUE(sim.takeEvents().empty());
}

TEST(Simulation, TopologyEventNamesCutOffRobotsWhenLinksGoDown) {
  // Estimation edges in list order: (0->1), (3->1), (0->2), (1->3), (2->3). With both
  // links out of the leader down, robots 1..3 (ids 2..4) hear only each other.
  Simulation sim(testscenes::paperCase1(5.0));
  auto hook = Hook([](Simulation& s) {
    if (s.sample() != 10) return;
    s.seams().estimationLinks[0].up = false;
    s.seams().estimationLinks[2].up = false;
    s.seams().topologyChanged = true;
  });
  for (int k = 0; k <= 10; ++k) sim.advance(&hook);
  const auto events = sim.takeEvents();
  // Topology at 0; at 10 the new topology, and robot 2 (id 3), whose only in-edge was
  // 0 -> 2, is isolated.
  ASSERT_EQ(events.size(), 3u);
  const SimEvent& e = events[1];
  EXPECT_EQ(e.kind, EventKind::kTopology);
  EXPECT_EQ(e.sample, 10);
  EXPECT_NEAR(e.t, 0.5, 1e-12);
  EXPECT_FALSE(e.spanningTree);
  EXPECT_EQ(e.robotIds, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(e.estimationEdges, 3);
  EXPECT_FALSE(sim.leaderReachability().spanningTree);
  EXPECT_EQ(sim.effectiveEstimationGraph().edgeCount(), 3u);
  EXPECT_EQ(events[2].kind, EventKind::kIsolated);
  EXPECT_EQ(events[2].sample, 10);
  EXPECT_EQ(events[2].robotIds, std::vector<int>{3});
  EXPECT_TRUE(sim.lastRecord().robots[2].isolated);
  EXPECT_FALSE(sim.lastRecord().robots[1].isolated);  // still hears 3 -> 1
}

TEST(Simulation, SetRoleMovesLeadershipAndReportsIt) {
  // Making robot 3 (id 4) a second leader is a topology change with two leaders.
  Simulation sim(testscenes::paperCase1(5.0));
  sim.advance();
  sim.takeEvents();
  sim.setRole(3, Role::kLeader);
  sim.advance();
  const auto events = sim.takeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].leaderIds, (std::vector<int>{1, 4}));
  EXPECT_EQ(sim.role(3), Role::kLeader);
  EXPECT_EQ(sim.lastRecord().robots[3].role, Role::kLeader);
}

TEST(Simulation, HaltedRobotStopsAndLeavesTheTeam) {
  // Robot 2 (index) is halted at sample 100 (5 s), moving at about 5 cm/s: its brakes
  // stop it within a few steps and it stays where it stopped, out of the team metrics.
  // (Left there, robot 3's slot sweeps into it at about 13 s and pushes it: the run
  // ends at 12 s, before that.)
  Simulation sim(testscenes::paperCase1(12.0));
  auto hook = Hook([](Simulation& s) {
    if (s.sample() == 100) s.seams().robots[2].motion = Motion::kHalted;
  });
  Eigen::Vector3d stoppedAt = Eigen::Vector3d::Zero();
  Vec2 otherAt = Vec2::Zero();
  while (sim.advance(&hook)) {
    const SampleRecord& rec = sim.lastRecord();
    if (rec.sample == 99) {
      EXPECT_TRUE(rec.robots[2].alive);
      EXPECT_EQ(rec.team.liveRobots, 4);
    }
    if (rec.sample == 110) {
      stoppedAt = rec.robots[2].pose;
      otherAt = rec.robots[1].handPoint;
    }
    if (rec.sample >= 100) {
      EXPECT_FALSE(rec.robots[2].alive);
      EXPECT_EQ(rec.team.liveRobots, 3);
    }
  }
  const SampleRecord& rec = sim.lastRecord();
  EXPECT_LT((rec.robots[2].pose - stoppedAt).norm(), 1e-4);
  EXPECT_GT((rec.robots[1].handPoint - otherAt).norm(), 0.25);  // the others drove on (~0.3 m)
  EXPECT_EQ(rec.robots[2].wheelSpeed[0], 0.0);
  EXPECT_EQ(rec.robots[2].wheelSpeed[1], 0.0);
}

TEST(Simulation, AbsentRobotIsExcludedFromMetrics) {
  // Robot 3 (index) is not present and holds a wildly wrong estimate. The team metrics are
  // over the three live robots: had it counted, the team estimation error would be > 14 m.
  SimulationDef def = testscenes::paperCase1(10.0);
  def.robots[3].active = false;
  def.robots[3].initialEstimate = FormationState(10.0, 10.0, 2.0);
  Simulation sim(def);
  while (sim.advance()) {
    const SampleRecord& rec = sim.lastRecord();
    EXPECT_EQ(rec.team.liveRobots, 3);
    EXPECT_FALSE(rec.robots[3].alive);
    EXPECT_LT(rec.team.estimationError, 0.1);
    EXPECT_LT(rec.team.estimationErrorRad, 0.1);
  }
  EXPECT_LT(sim.teamSummary(Metric::kEstimationError).max, 0.1);
  EXPECT_LT(sim.teamSummary(Metric::kFormationError).settledMean, 0.01);
  EXPECT_EQ(sim.robotSummary(3, Metric::kEstimationError).samples, 0);
  EXPECT_EQ(sim.robotSummary(0, Metric::kEstimationError).samples, 200);
}

TEST(Simulation, AbsentRobotIsNotHeard) {
  // A robot that is not present is "not in the world". The topology verdict already counts
  // its edges as gone (its follower is cut off); its messages must not reach the follower
  // either. Leader 0 (absent, estimate (1, 1, 0)) -> simple follower 1 (estimate 0).
  SimulationDef def;
  def.duration = 2.0;
  def.pose = PoseSource::kTruth;
  def.isolated = IsolatedPolicy::kHold;
  def.estimationGraph = Digraph(2);
  def.estimationGraph.addEdge(0, 1);
  def.controlGraph = Digraph(2);
  RobotDef leader;
  leader.id = 1;
  leader.role = Role::kLeader;
  leader.active = false;
  leader.initialEstimate = FormationState(1.0, 1.0, 0.0);
  leader.startPose = Eigen::Vector3d(-3.0, 0.0, 0.0);
  RobotDef follower;
  follower.id = 2;
  follower.role = Role::kSimple;
  follower.startPose = Eigen::Vector3d(-0.15, 0.0, 0.0);
  def.robots = {leader, follower};
  Simulation sim(def);
  sim.advance();
  const auto events = sim.takeEvents();
  ASSERT_GE(events.size(), 1u);
  EXPECT_EQ(events[0].kind, EventKind::kTopology);
  EXPECT_EQ(events[0].robotIds, std::vector<int>{2});  // the verdict: follower cut off
  // ... and the follower is reported isolated from the start.
  const bool isolatedEvent = std::any_of(events.begin(), events.end(), [](const SimEvent& e) {
    return e.kind == EventKind::kIsolated && e.robotIds == std::vector<int>{2};
  });
  EXPECT_TRUE(isolatedEvent);
  while (sim.advance()) {
  }
  // So the follower is isolated and, with the hold policy, keeps its own estimate
  // instead of being pulled to the absent robot's (1, 1).
  EXPECT_TRUE(sim.lastRecord().robots[1].isolated);
  EXPECT_LT(sim.lastRecord().robots[1].estimate.head<2>().norm(), 1e-12);
}

TEST(Simulation, ValidateRefusesValuesThatWouldMakeBox2DAssert) {
  // Each of these reached Box2D as an infinite float or a zero-area box.
  auto problemsWith = [](auto change) {
    SimulationDef def = testscenes::paperCase1();
    change(def);
    return validate(def);
  };
  EXPECT_FALSE(problemsWith([](SimulationDef& d) { d.robots[0].startPose.x() = 1e308; }).empty());
  EXPECT_FALSE(problemsWith([](SimulationDef& d) { d.robots[0].startPose.z() = 1e300; }).empty());
  EXPECT_FALSE(problemsWith([](SimulationDef& d) { d.robots[1].type.length = 1e-320; }).empty());
  EXPECT_FALSE(problemsWith([](SimulationDef& d) { d.robots[1].type.width = 9.2e18; }).empty());
  EXPECT_FALSE(problemsWith([](SimulationDef& d) { d.robots[2].type.axleOffset = -1e308; }).empty());
  EXPECT_FALSE(problemsWith([](SimulationDef& d) { d.world.walls.push_back({{0, 0}, {1, 0}, 9.2e18}); }).empty());
  EXPECT_FALSE(problemsWith([](SimulationDef& d) { d.duration = 1e20; }).empty());
  EXPECT_FALSE(problemsWith([](SimulationDef& d) { d.robots[3].alpha = 1e308; }).empty());
  EXPECT_FALSE(problemsWith([](SimulationDef& d) { d.robots[3].type.mass = std::nan(""); }).empty());
  // A huge duration counts its samples without overflowing.
  SimulationDef huge = testscenes::paperCase1();
  huge.duration = 1e300;
  EXPECT_EQ(huge.totalSamples(), kNeverSample);
}

// Seconds to samples saturates both ways: a time past any run is "never", not a wrap to a
// negative start (4.6e17 s at 0.05 s was -9.2e18 samples), and a start plus a length of
// "never" still fits an int64.
TEST(Simulation, SampleCountsSaturateInsteadOfWrapping) {
  EXPECT_EQ(samplesIn(1.0, 0.05), 20);
  EXPECT_EQ(samplesIn(0.024, 0.05), 0);
  EXPECT_EQ(samplesIn(0.025, 0.05), 1);  // halves round away from zero, as llround did
  EXPECT_EQ(samplesIn(-3.0, 0.05), 0);
  EXPECT_EQ(samplesIn(std::nan(""), 0.05), 0);
  EXPECT_EQ(samplesIn(4.6e17, 0.05), kNeverSample);
  EXPECT_EQ(samplesIn(1e308, 0.05), kNeverSample);
  EXPECT_EQ(samplesIn(std::numeric_limits<double>::infinity(), 0.05), kNeverSample);
  EXPECT_LT(kNeverSample, std::numeric_limits<std::int64_t>::max() / 2);  // a start plus a length fits
}

// A stop asked for while a sample's physics steps run ends that sample at the next step:
// the simulation is then finished, the sample not counted, and it does not go on.
TEST(Simulation, AStopCutsALongSampleShortAtAPhysicsStep) {
  SimulationDef def = testscenes::paperCase1();
  Simulation sim(def);
  ASSERT_TRUE(sim.advance());
  std::atomic<bool> stop{true};
  sim.setStopFlag(&stop);
  const std::int64_t steps = sim.step();
  EXPECT_FALSE(sim.advance());
  EXPECT_TRUE(sim.cutShort());
  EXPECT_TRUE(sim.finished());
  EXPECT_EQ(sim.sample(), 1);
  EXPECT_EQ(sim.step(), steps) << "no physics step after the stop";
  EXPECT_FALSE(sim.advance());
}

TEST(Simulation, NonFiniteStateStopsTheRunWithAnEvent) {
  // gamma T = 5e4: the estimator's error grows 5e4-fold a sample and overflows in ~70.
  SimulationDef def = testscenes::paperCase1();
  def.gamma = 1e6;
  ASSERT_TRUE(validate(def).empty());
  Simulation sim(def);
  std::vector<SimEvent> events;
  std::int64_t samples = 0;
  while (sim.advance()) {
    ++samples;
    for (SimEvent& e : sim.takeEvents()) events.push_back(std::move(e));
  }
  for (SimEvent& e : sim.takeEvents()) events.push_back(std::move(e));
  ASSERT_TRUE(sim.failure().has_value());
  EXPECT_TRUE(sim.finished());
  EXPECT_LT(samples, 200);
  EXPECT_EQ(sim.failure()->sample, samples);
  EXPECT_GE(sim.failure()->robotId, 1);
  EXPECT_NE(sim.failure()->message().find("is not a finite number at sample " + std::to_string(samples)),
            std::string::npos);
  ASSERT_FALSE(events.empty());
  const SimEvent& last = events.back();
  EXPECT_EQ(last.kind, EventKind::kNonFinite);
  EXPECT_EQ(last.robotIds, std::vector<int>{sim.failure()->robotId});
  EXPECT_EQ(last.quantity, sim.failure()->quantity);
  EXPECT_FALSE(sim.advance());  // it stays stopped
}

TEST(Simulation, FiniteRunHasNoFailure) {
  SimulationDef def = testscenes::paperCase1();
  def.duration = 2.0;
  Simulation sim(def);
  sim.run();
  EXPECT_FALSE(sim.failure().has_value());
  EXPECT_EQ(sim.sample(), sim.def().totalSamples());
}
