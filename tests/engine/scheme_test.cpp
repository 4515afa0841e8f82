// The scheme interface's contract: the paper's scheme written through it gives the
// built-in records bit for bit (so the interface carries everything the scheme needs),
// faults on the seams act on a scheme's messages, and the baselines' equations on
// hand-computed cases.
#include "test_scenes.hpp"

#include "../../engine/src/schemes/builtin_schemes.hpp"

#include <formsim/engine/scheme_registry.hpp>
#include <formsim/engine/simulation.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

namespace formsim::engine {
namespace {

// Every double of every sample's record.
std::vector<std::vector<double>> recordsOf(SimulationDef def, int samples, void (*fault)(Simulation&, int) = nullptr) {
  Simulation sim(std::move(def));
  std::vector<std::vector<double>> out;
  for (int k = 0; k < samples && !sim.finished(); ++k) {
    if (fault) fault(sim, k);
    sim.advance();
    out.push_back(testscenes::allDoubles(sim.lastRecord()));
  }
  return out;
}

// The paper's scheme through the interface, counting its robots' steps (so a test knows
// the interface, not the built-in path, ran).
class CountedSorensenRen : public SorensenRenScheme {
 public:
  void step(const RobotView& view, std::span<double> state, RobotOutput& out) const override {
    ++steps;
    SorensenRenScheme::step(view, state, out);
  }
  mutable std::atomic<int> steps{0};
};

SimulationDef throughTheInterface(SimulationDef def, std::shared_ptr<CountedSorensenRen>* counted = nullptr) {
  auto scheme = std::make_shared<CountedSorensenRen>();
  if (counted) *counted = scheme;
  def.scheme = scheme;
  return def;
}

TEST(Scheme, ThePapersSchemeThroughTheInterfaceGivesTheBuiltInRecordsBitForBit) {
  const SimulationDef def = testscenes::paperCase1(20.0);
  const auto builtIn = recordsOf(def, 400);
  ASSERT_EQ(builtIn.size(), 400u);
  std::shared_ptr<CountedSorensenRen> counted;
  EXPECT_EQ(recordsOf(throughTheInterface(def, &counted), 400), builtIn);
  EXPECT_EQ(counted->steps.load(), 400 * 4) << "every robot's sample went through the interface";
  SimulationDef threads = throughTheInterface(def);
  threads.threads = 2;
  EXPECT_EQ(recordsOf(threads, 400), builtIn) << "any thread count, the same bits";
}

// A link down, a delayed link and a byzantine leader, written into the seams as the fault
// scheduler does: the scheme's messages are delivered, held and falsified as the paper's.
void linkFaults(Simulation& sim, int k) {
  Seams& seams = sim.seams();
  if (k == 40) {
    seams.estimationLinks[0].up = false;
    seams.controlLinks[1].delaySamples = 3;
    seams.robots[0].sentEstimateError = FormationState(0.3, -0.2, 0.1);
    seams.topologyChanged = true;
  }
  if (k == 120) {
    seams.estimationLinks[0].up = true;
    seams.robots[0].sentEstimateError = FormationState::Zero();
    seams.topologyChanged = true;
  }
  if (k >= 60 && k < 70) seams.controlLinks[2].lostNow = (k % 2) == 0;
}

TEST(Scheme, LinkFaultsAndAByzantineLeaderActOnASchemesMessagesAsOnThePapers) {
  SimulationDef def = testscenes::paperCase1(20.0);
  def.messageHistory = 4;
  const auto builtIn = recordsOf(def, 300, linkFaults);
  EXPECT_EQ(recordsOf(throughTheInterface(def), 300, linkFaults), builtIn);
  EXPECT_NE(builtIn, recordsOf(def, 300)) << "the faults changed the run";
}

std::shared_ptr<const Scheme> make(const std::string& name, SchemeParams params = {}) {
  const SchemeEntry* entry = findScheme(name);
  EXPECT_NE(entry, nullptr) << name;
  return entry->make(withDefaults(*entry, params));
}

// A view of robot 0 of the paper's box at hand point `r`, heading 0.
struct HandView {
  SimulationDef sim = testscenes::paperCase1(1.0);
  std::vector<ReceivedMessage> control;
  std::vector<double> payload;
  RobotView view;
  explicit HandView(Vec2 r, Role role) {
    view.robot = 0;
    view.role = role;
    view.handPoint = r;
    view.pose = Eigen::Vector3d(r.x() - 0.15, r.y(), 0.0);
    view.def = &sim.robots[0];
    view.sim = &sim;
  }
};

TEST(Scheme, ReferenceBroadcastSteersEveryRobotToItsSlotOfTheTrueReference) {
  const auto scheme = make("reference_broadcast");
  EXPECT_TRUE(scheme->readsReferenceEverywhere());
  EXPECT_EQ(scheme->layout().estimationSize + scheme->layout().controlSize, 0);
  HandView h(Vec2(0.0, 0.0), Role::kSimple);  // a follower reads it too
  h.sim.robots[0].offset = Vec2(1.0, 0.0);
  h.sim.robots[0].alpha = 2.0;
  // xi_d = (1, 2, pi/2), turning at 0.5 rad/s and moving at (0.1, 0): the slot is
  // (1, 2) + R(pi/2)(1, 0) = (1, 3); its velocity (0.1, 0) + 0.5 perp((0, 1)) = (-0.4, 0).
  h.view.reference = ReferenceSample{FormationState(1.0, 2.0, kPi / 2), FormationState(0.1, 0.0, 0.5)};
  RobotOutput out;
  scheme->step(h.view, {}, out);
  EXPECT_NEAR(out.desiredPoint.x(), 1.0, 1e-12);
  EXPECT_NEAR(out.desiredPoint.y(), 3.0, 1e-12);
  // u = (-0.4, 0) - 2 ((0, 0) - (1, 3)) = (1.6, 6).
  EXPECT_NEAR(out.command.x(), 1.6, 1e-12);
  EXPECT_NEAR(out.command.y(), 6.0, 1e-12);
  EXPECT_EQ(out.estimate, h.view.reference->xi);
}

TEST(Scheme, LeaderFollowerSteersToItsSlotBesideItsHeaviestInNeighbour) {
  const auto scheme = make("leader_follower", {{"feedforward", 0.5}});
  const MessageLayout layout = scheme->layout();
  ASSERT_EQ(layout.controlSize, 5);
  EXPECT_EQ(layout.estimateGraph, SchemeGraph::kControl);
  HandView h(Vec2(2.0, 0.0), Role::kSimple);
  h.sim.robots[0].offset = Vec2(0.0, 1.0);
  h.sim.robots[0].alpha = 1.0;
  // Two in-neighbours; the heavier (weight 2) is the predecessor, its frame (1, 1, pi/2)
  // moving at (0.2, 0). The slot: (1, 1) + R(pi/2)(0, 1) = (0, 1).
  const std::vector<double> light{9.0, 9.0, 0.0, 5.0, 5.0};
  const std::vector<double> heavy{1.0, 1.0, kPi / 2, 0.2, 0.0};
  h.control.push_back({1, 2, false, 1.0, 3, true, light});
  h.control.push_back({2, 3, false, 2.0, 3, false, heavy});  // held, not fresh: still followed
  h.view.control = h.control;
  std::vector<double> sent(5), column(1);
  RobotOutput out;
  out.controlMessage = sent;
  out.columns = column;
  scheme->step(h.view, {}, out);
  EXPECT_EQ(column[0], 3.0) << "its own column names the predecessor, robot id 3";
  EXPECT_NEAR(out.desiredPoint.x(), 0.0, 1e-12);
  EXPECT_NEAR(out.desiredPoint.y(), 1.0, 1e-12);
  // u = 0.5 (0.2, 0) - 1 ((2, 0) - (0, 1)) = (-1.9, 1).
  EXPECT_NEAR(out.command.x(), -1.9, 1e-12);
  EXPECT_NEAR(out.command.y(), 1.0, 1e-12);
  EXPECT_EQ(out.estimate, FormationState(1.0, 1.0, kPi / 2));
  // It sends the frame its own place implies at the heading it steers by, pi/2:
  // (2, 0) - R(pi/2)(0, 1) = (3, 0); and its command.
  EXPECT_NEAR(sent[0], 3.0, 1e-12);
  EXPECT_NEAR(sent[1], 0.0, 1e-12);
  EXPECT_NEAR(sent[2], kPi / 2, 1e-12);
  EXPECT_NEAR(sent[3], -1.9, 1e-12);
  EXPECT_NEAR(sent[4], 1.0, 1e-12);
}

TEST(Scheme, ALeaderFollowerWithNoOneToFollowStandsStillAndSaysSo) {
  const auto scheme = make("leader_follower");
  HandView h(Vec2(2.0, 0.0), Role::kSimple);
  std::vector<double> sent(5), column{-1.0};
  RobotOutput out;
  out.controlMessage = sent;
  out.columns = column;
  scheme->step(h.view, {}, out);
  EXPECT_EQ(column[0], 0.0);
  EXPECT_EQ(out.command, Vec2::Zero());
  EXPECT_TRUE(out.isolated);
}

TEST(Scheme, TheRegistryListsTheBuiltInsAndTakesNoNameTwice) {
  const std::vector<std::string> names = schemeNames();
  for (const char* name : {"leader_follower", "reference_broadcast", "sorensen_ren"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  EXPECT_FALSE(registerScheme({"sorensen_ren", "again", {}, [](const SchemeParams&) { return std::shared_ptr<const Scheme>(); }}));
  EXPECT_EQ(findScheme(kDefaultScheme)->make({}), nullptr) << "the default runs by the engine's own code";
}

TEST(Scheme, ASchemeOnRobotClocksIsRefusedByValidate) {
  SimulationDef def = testscenes::paperCase1(1.0);
  def.scheme = make("reference_broadcast");
  def.schemeName = "reference_broadcast";
  EXPECT_TRUE(validate(def).empty());
  def.execution.messages.latency = testscenes::constant(0.01);
  EXPECT_FALSE(validate(def).empty());
}

}  // namespace
}  // namespace formsim::engine

namespace formsim::engine {
namespace {

// What a robot holds from its neighbours reads the same whichever way the paper's scheme
// runs: the built-in messages are laid out as its interface form sends them.
TEST(Scheme, HeldMessagesReadTheSameForTheBuiltInAndTheInterfaceForm) {
  const SimulationDef def = testscenes::paperCase1(2.0);
  Simulation builtIn(def), viaInterface(throughTheInterface(def));
  for (int k = 0; k < 30; ++k) {
    builtIn.advance();
    viaInterface.advance();
  }
  for (int robot = 0; robot < 4; ++robot) {
    for (SchemeGraph g : {SchemeGraph::kEstimation, SchemeGraph::kControl}) {
      const std::vector<HeldMessage> a = builtIn.heldMessages(robot, g), b = viaInterface.heldMessages(robot, g);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t e = 0; e < a.size(); ++e) {
        EXPECT_EQ(a[e].sender, b[e].sender);
        EXPECT_EQ(a[e].sentAt, 28);  // sent after sample 28, delivered at 29
        EXPECT_TRUE(a[e].fresh);
        EXPECT_EQ(a[e].payload, b[e].payload);
        EXPECT_EQ(a[e].payload.size(), g == SchemeGraph::kEstimation ? 6u : 2u);
      }
    }
  }
  ASSERT_TRUE(builtIn.estimatorSpectralRadius().has_value());
  EXPECT_LT(*builtIn.estimatorSpectralRadius(), 1.0);
}

}  // namespace
}  // namespace formsim::engine
