// The communication layer: outboxes, message history, per-link inboxes and the link seams.
#include "communication.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace formsim::engine;

namespace {

// Estimation graph 0 -> 1, 2 -> 1, 1 -> 2 (edge list order: (0->1), (2->1), (1->2));
// control graph 1 -> 0.
struct Net {
  Digraph estimation{3};
  Digraph control{3};
  Seams seams;
  std::vector<RobotMessage> initial;
  explicit Net() {
    estimation.addEdge(0, 1);
    estimation.addEdge(2, 1);
    estimation.addEdge(1, 2);
    control.addEdge(1, 0);
    seams.robots.assign(3, RobotSeam{});
    seams.estimationLinks.assign(estimation.edgeCount(), LinkSeam{});
    seams.controlLinks.assign(control.edgeCount(), LinkSeam{});
    for (int i = 0; i < 3; ++i) {
      RobotMessage m;
      m.xi = FormationState(10.0 + i, 0.0, 0.0);
      initial.push_back(m);
    }
  }
  CommunicationLayer layer(int history) const { return CommunicationLayer(estimation, control, initial, history); }
};

// What each robot sends at the end of sample k: xi.x = 100 k + robot.
std::vector<RobotMessage> outboxes(std::int64_t k) {
  std::vector<RobotMessage> out(3);
  for (int i = 0; i < 3; ++i) {
    out[i].xi = FormationState(100.0 * k + i, 0.0, 0.0);
    out[i].xidot = FormationState(0.0, 1.0 * k, 0.0);
    out[i].trackingError = Vec2(k, -i);
  }
  return out;
}

// Every robot's message of sample k, each filled in place as a robot's pass fills its own.
void sendAll(CommunicationLayer& comm, std::int64_t k, const std::vector<RobotMessage>& messages) {
  for (std::size_t i = 0; i < messages.size(); ++i) {
    RobotMessage& m = comm.outgoing(k, static_cast<int>(i));
    m.xi = messages[i].xi;
    m.xidot = messages[i].xidot;
    m.trackingError = messages[i].trackingError;
  }
  comm.sent(k);
}

}  // namespace

TEST(Communication, InitialInboxesHoldTheInitialMessage) {
  Net net;
  CommunicationLayer comm = net.layer(1);
  // Before any delivery, the neighbours' initial estimates, zero rate, not fresh.
  ASSERT_EQ(comm.estimationInboxes(1).size(), 2u);
  EXPECT_EQ(comm.estimationInboxes(1)[0].message.xi.x(), 10.0);  // from robot 0
  EXPECT_EQ(comm.estimationInboxes(1)[1].message.xi.x(), 12.0);  // from robot 2
  EXPECT_EQ(comm.estimationInboxes(1)[0].message.xidot, FormationState::Zero());
  EXPECT_FALSE(comm.estimationInboxes(1)[0].fresh);
  EXPECT_EQ(comm.estimationInboxes(0).size(), 0u);
  // Delivery at sample 0 hands them over as fresh: every robot starts with its neighbours.
  comm.deliver(0, net.seams);
  EXPECT_TRUE(comm.estimationInboxes(1)[0].fresh);
  EXPECT_EQ(comm.estimationInboxes(1)[0].message.sentAt, -1);
  EXPECT_EQ(comm.estimationInboxes(2)[0].message.xi.x(), 11.0);
  EXPECT_TRUE(comm.controlInboxes(0)[0].fresh);
  EXPECT_EQ(comm.estimationEdgeBegin(1), 0);
  EXPECT_EQ(comm.estimationEdgeBegin(2), 2);
  EXPECT_EQ(comm.controlEdgeBegin(1), 1);
}

TEST(Communication, SendThenDeliverGivesFreshMessages) {
  Net net;
  CommunicationLayer comm = net.layer(1);
  comm.deliver(0, net.seams);
  sendAll(comm, 0, outboxes(0));
  comm.deliver(1, net.seams);
  const EstimationInbox& in = comm.estimationInboxes(2)[0];  // 1 -> 2
  EXPECT_TRUE(in.fresh);
  EXPECT_EQ(in.message.xi.x(), 1.0);
  EXPECT_EQ(in.message.sentAt, 0);
  sendAll(comm, 1, outboxes(1));
  comm.deliver(2, net.seams);
  EXPECT_EQ(comm.estimationInboxes(2)[0].message.xi.x(), 101.0);
  EXPECT_EQ(comm.estimationInboxes(2)[0].message.xidot.y(), 1.0);
  EXPECT_EQ(comm.controlInboxes(0)[0].message.trackingError, Vec2(1.0, -1.0));
}

TEST(Communication, DownLostOrSilentGivesNoFreshMessage) {
  Net net;
  CommunicationLayer comm = net.layer(1);
  comm.deliver(0, net.seams);
  sendAll(comm, 0, outboxes(0));
  net.seams.estimationLinks[0].up = false;      // 0 -> 1 down
  net.seams.estimationLinks[1].lostNow = true;  // 2 -> 1 loses this sample's message
  net.seams.robots[1].sends = false;            // 1 is silent: 1 -> 2 and 1 -> 0 (control)
  comm.deliver(1, net.seams);
  for (const EstimationInbox& in : comm.estimationInboxes(1)) EXPECT_FALSE(in.fresh);
  EXPECT_FALSE(comm.estimationInboxes(2)[0].fresh);
  EXPECT_FALSE(comm.controlInboxes(0)[0].fresh);
  // The inbox still holds the last message it delivered (the initial one).
  EXPECT_EQ(comm.estimationInboxes(1)[0].message.xi.x(), 10.0);
  // Back up: the next sample's message arrives.
  net.seams = Net().seams;
  sendAll(comm, 1, outboxes(1));
  comm.deliver(2, net.seams);
  EXPECT_TRUE(comm.estimationInboxes(1)[0].fresh);
  EXPECT_EQ(comm.estimationInboxes(1)[0].message.xi.x(), 100.0);
}

TEST(Communication, DelayTwoDeliversTheMessageSentTwoSamplesEarlier) {
  // With delaySamples = 2 the message sent after sample k - 3 arrives at sample k
  // (instead of the one sent after k - 1). The history must hold 3 samples.
  Net net;
  CommunicationLayer comm = net.layer(3);
  for (auto& link : net.seams.estimationLinks) link.delaySamples = 2;
  comm.deliver(0, net.seams);
  EXPECT_TRUE(comm.estimationInboxes(1)[0].fresh);  // the initial message, as always at 0
  for (std::int64_t k = 1; k <= 8; ++k) {
    sendAll(comm, k - 1, outboxes(k - 1));
    comm.deliver(k, net.seams);
    const EstimationInbox& in = comm.estimationInboxes(1)[0];
    if (k < 3) {
      EXPECT_FALSE(in.fresh) << k;  // nothing old enough yet
    } else {
      EXPECT_TRUE(in.fresh) << k;
      EXPECT_EQ(in.message.sentAt, k - 3);
      EXPECT_EQ(in.message.xi.x(), 100.0 * (k - 3));
    }
  }
  // A history of 2 cannot hold a message that old: nothing is delivered.
  CommunicationLayer shortHistory = net.layer(2);
  shortHistory.deliver(0, net.seams);
  for (std::int64_t k = 1; k <= 6; ++k) {
    sendAll(shortHistory, k - 1, outboxes(k - 1));
    shortHistory.deliver(k, net.seams);
    EXPECT_FALSE(shortHistory.estimationInboxes(1)[0].fresh) << k;
  }
}

TEST(Communication, NoReorderingUnlessAllowed) {
  // A delay that grows from 0 to 3 at sample 6 would deliver the message of sample 2 after
  // the one of sample 4: it is dropped unless the link allows reordering. A delay that
  // shrinks only skips ahead.
  for (bool reorder : {false, true}) {
    SCOPED_TRACE(reorder ? "reorder" : "in order");
    Net net;
    CommunicationLayer comm = net.layer(5);
    comm.deliver(0, net.seams);
    for (std::int64_t k = 1; k <= 5; ++k) {
      sendAll(comm, k - 1, outboxes(k - 1));
      comm.deliver(k, net.seams);
    }
    EXPECT_EQ(comm.estimationInboxes(1)[0].message.sentAt, 4);
    net.seams.estimationLinks[0].delaySamples = 3;
    net.seams.estimationLinks[0].reorder = reorder;
    sendAll(comm, 5, outboxes(5));
    comm.deliver(6, net.seams);
    const EstimationInbox& in = comm.estimationInboxes(1)[0];
    EXPECT_EQ(in.fresh, reorder);
    EXPECT_EQ(in.message.sentAt, reorder ? 2 : 4);
    // Shrinking back to 0 jumps to the newest message in either case.
    net.seams.estimationLinks[0].delaySamples = 0;
    sendAll(comm, 6, outboxes(6));
    comm.deliver(7, net.seams);
    EXPECT_TRUE(comm.estimationInboxes(1)[0].fresh);
    EXPECT_EQ(comm.estimationInboxes(1)[0].message.sentAt, 6);
    // The other link of robot 1 was untouched throughout.
    EXPECT_EQ(comm.estimationInboxes(1)[1].message.sentAt, 6);
  }
}

TEST(Communication, ConstantDelayDeliversEverySample) {
  // Delay 1 held constant: one fresh, strictly newer message per sample (no duplicates).
  Net net;
  CommunicationLayer comm = net.layer(2);
  net.seams.estimationLinks[2].delaySamples = 1;  // 1 -> 2
  comm.deliver(0, net.seams);
  sendAll(comm, 0, outboxes(0));
  comm.deliver(1, net.seams);
  EXPECT_FALSE(comm.estimationInboxes(2)[0].fresh);  // the initial message again: a duplicate
  for (std::int64_t k = 2; k <= 6; ++k) {
    sendAll(comm, k - 1, outboxes(k - 1));
    comm.deliver(k, net.seams);
    EXPECT_TRUE(comm.estimationInboxes(2)[0].fresh);
    EXPECT_EQ(comm.estimationInboxes(2)[0].message.sentAt, k - 2);
  }
}
