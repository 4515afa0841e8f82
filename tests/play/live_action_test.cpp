#include "core/live_action.hpp"

#include <gtest/gtest.h>

namespace formsim::play {
namespace {

TEST(LiveAction, NamesRoundTrip) {
  for (ActionKind k :
       {ActionKind::kKill, ActionKind::kRestore, ActionKind::kMakeLeader,
        ActionKind::kMakeIntelligent, ActionKind::kMakeSimple, ActionKind::kDropLink,
        ActionKind::kRestoreLink, ActionKind::kHoldReference, ActionKind::kReleaseReference}) {
    EXPECT_EQ(actionFromName(actionName(k)), k) << actionName(k);
  }
  EXPECT_FALSE(actionFromName("explode"));
}

TEST(LiveAction, KillIsAHaltingRobotLossOnTheRobot) {
  LiveAction kill{ActionKind::kKill};
  kill.robotId = 3;
  const faults::FaultDef d = liveFaultDef(kill, "live1_kill_3", 2.5);
  EXPECT_EQ(d.id, "live1_kill_3");
  EXPECT_EQ(d.kind, faults::FaultKind::kRobotLoss);
  EXPECT_EQ(d.lossMode, faults::LossMode::kHalt);
  EXPECT_DOUBLE_EQ(d.at.value, 2.5);
  EXPECT_FALSE(d.at.random);
  EXPECT_FALSE(d.duration.has_value());
  ASSERT_EQ(d.targets.size(), 1u);
  EXPECT_EQ(d.targets[0].kind, faults::TargetSpec::Kind::kRobot);
  EXPECT_EQ(d.targets[0].robotId, 3);
}

TEST(LiveAction, RoleChangesAreLeaderAddAndLeaderRemove) {
  LiveAction a{ActionKind::kMakeLeader};
  a.robotId = 2;
  EXPECT_EQ(liveFaultDef(a, "x", 0).kind, faults::FaultKind::kLeaderAdd);
  a.kind = ActionKind::kMakeSimple;
  faults::FaultDef simple = liveFaultDef(a, "x", 0);
  EXPECT_EQ(simple.kind, faults::FaultKind::kLeaderRemove);
  EXPECT_EQ(simple.followerKind, engine::Role::kSimple);
  a.kind = ActionKind::kMakeIntelligent;
  EXPECT_EQ(liveFaultDef(a, "x", 0).followerKind, engine::Role::kIntelligent);
}

TEST(LiveAction, DropIsAWindowDropoutOnOneLinkOfOneGraph) {
  LiveAction a{ActionKind::kDropLink};
  a.link = {1, 3, engine::GraphKind::kControl};
  const faults::FaultDef d = liveFaultDef(a, "x", 1.0);
  EXPECT_EQ(d.kind, faults::FaultKind::kLinkDropout);
  EXPECT_EQ(d.dropout, faults::DropoutMode::kWindow);
  EXPECT_EQ(d.graph, faults::GraphSelection::kControl);
  ASSERT_EQ(d.targets.size(), 1u);
  EXPECT_EQ(d.targets[0].kind, faults::TargetSpec::Kind::kEdge);
  EXPECT_EQ(d.targets[0].from, 1);
  EXPECT_EQ(d.targets[0].to, 3);
  EXPECT_FALSE(d.targets[0].bothWays);
  EXPECT_FALSE(d.symmetric);
}

TEST(LiveAction, OnlyFaultActionsAddFaults) {
  EXPECT_TRUE(addsFault(ActionKind::kKill));
  EXPECT_TRUE(addsFault(ActionKind::kDropLink));
  EXPECT_FALSE(addsFault(ActionKind::kRestore));
  EXPECT_FALSE(addsFault(ActionKind::kRestoreLink));
  EXPECT_FALSE(addsFault(ActionKind::kHoldReference));
}

}  // namespace
}  // namespace formsim::play
