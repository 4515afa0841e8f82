// Fault kinds by name, as scenario files and outputs spell them.
#include <formsim/faults/fault_def.hpp>

#include <gtest/gtest.h>

#include <set>
#include <string>

using formsim::faults::FaultKind;
using formsim::faults::faultKindFromName;
using formsim::faults::faultKindName;

TEST(FaultKindNames, EveryKindRoundTrips) {
  const FaultKind kinds[] = {FaultKind::kRobotLoss,    FaultKind::kLinkDropout,     FaultKind::kPartition,
                             FaultKind::kLeaderSwitch, FaultKind::kLeaderAdd,       FaultKind::kLeaderRemove,
                             FaultKind::kCommDelay,    FaultKind::kByzantineLeader, FaultKind::kSensor,
                             FaultKind::kActuator,     FaultKind::kRobotJoin};
  std::set<std::string> names;
  for (FaultKind kind : kinds) {
    const std::string name(faultKindName(kind));
    EXPECT_NE(name, "?");
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_EQ(faultKindFromName(name), kind) << name;
  }
  EXPECT_EQ(faultKindName(FaultKind::kRobotLoss), "robot_loss");
  EXPECT_EQ(faultKindName(FaultKind::kByzantineLeader), "byzantine_leader");
  EXPECT_EQ(faultKindName(FaultKind::kRobotJoin), "robot_join");
  EXPECT_FALSE(faultKindFromName("robot-loss").has_value());
  EXPECT_FALSE(faultKindFromName("").has_value());
}
