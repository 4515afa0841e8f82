// Collision accounting (engine/src/contact_log.cpp, chassis_proximity.cpp): contacts
// between robots and with obstacles are events with the bodies and an impulse, their
// time is counted, and the chassis' closest approach is measured; the safety layer
// takes the same robots past each other without one.
#include "test_scenes.hpp"

#include <formsim/engine/simulation.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace formsim::engine;

namespace {

// Two robots 3 m apart whose slots are each other's starts, 3 cm aside: they meet head on.
SimulationDef swap(bool safety) {
  SimulationDef def;
  def.duration = 12.0;
  def.pose = PoseSource::kTruth;
  for (int i = 0; i < 2; ++i) {
    RobotDef r;
    r.id = i + 1;
    r.role = Role::kLeader;
    const double side = i == 0 ? -1.0 : 1.0;
    r.offset = {-side * 1.5, 0.03 * i};
    r.startPose = {side * (1.5 + testscenes::kHandOffset), 0.03 * i, i == 0 ? 0.0 : kPi};
    def.robots.push_back(r);
  }
  def.estimationGraph = Digraph(2);
  def.controlGraph = Digraph(2);
  def.safety.enabled = safety;
  return def;
}

std::vector<SimEvent> contactEvents(Simulation& sim) {
  std::vector<SimEvent> out;
  while (sim.advance())
    for (SimEvent& e : sim.takeEvents())
      if (e.kind == EventKind::kContact) out.push_back(std::move(e));
  return out;
}

}  // namespace

TEST(ContactLog, AHeadOnMeetingIsAnEventWithBothRobotsAndItsImpulse) {
  Simulation sim(swap(false));
  const std::vector<SimEvent> contacts = contactEvents(sim);
  ASSERT_FALSE(contacts.empty());
  const SimEvent& first = contacts.front();
  EXPECT_EQ(first.robotIds, (std::vector<int>{1, 2}));
  EXPECT_EQ(first.contactWith, ContactWith::kRobot);
  EXPECT_GT(first.normalImpulse, 0.1);  // N s: two 3.6 kg robots meeting at speed
  EXPECT_GT(first.t, 0.5);
  const ContactSummary team = sim.teamContacts();
  EXPECT_EQ(team.contacts, static_cast<std::int64_t>(contacts.size()));
  EXPECT_EQ(team.robotContacts, team.contacts);
  EXPECT_EQ(sim.robotContacts(0).contacts, team.contacts);  // a robot-robot contact counts for both
  EXPECT_GT(team.contactTime, 1.0);                          // they stay jammed
  EXPECT_EQ(sim.robotContacts(1).contactTime, team.contactTime);
  EXPECT_LT(team.minChassisDistance, 0.02);                  // within Box2D's skin
  WorldSnapshot snapshot;
  sim.fillSnapshot(snapshot);
  EXPECT_NEAR(snapshot.robots[0].lastContact, contacts.back().t, 1e-12);
}

TEST(ContactLog, TheSafetyLayerTakesThemPastWithoutAContact) {
  Simulation sim(swap(true));
  EXPECT_TRUE(contactEvents(sim).empty());
  const ContactSummary team = sim.teamContacts();
  EXPECT_EQ(team.contacts, 0);
  EXPECT_EQ(team.contactTime, 0.0);
  EXPECT_GT(team.minChassisDistance, 0.1);
  EXPECT_GT(sim.lastRecord().robots[0].pose.x(), 1.0);  // and they did swap
  ASSERT_TRUE(sim.safetySummary(0).has_value());
  EXPECT_GT(sim.safetySummary(0)->changedSamples, 0);
  EXPECT_FALSE(Simulation(swap(false)).safetySummary(0).has_value());
}

TEST(ContactLog, ARobotDrivenIntoAnObstacleNamesIt) {
  SimulationDef def = swap(false);
  def.robots.pop_back();
  def.estimationGraph = Digraph(1);
  def.controlGraph = Digraph(1);
  ObstacleDef block;
  block.centre = {0.0, 0.0};
  block.size = {0.4, 2.0};
  def.world.obstacles.push_back(ObstacleDef{});  // index 0, out of the way
  def.world.obstacles[0].centre = {0.0, 4.0};
  def.world.obstacles.push_back(block);
  Simulation sim(def);
  const std::vector<SimEvent> contacts = contactEvents(sim);
  ASSERT_FALSE(contacts.empty());
  EXPECT_EQ(contacts.front().robotIds, std::vector<int>{1});
  EXPECT_EQ(contacts.front().contactWith, ContactWith::kObstacle);
  EXPECT_EQ(contacts.front().contactIndex, 1);
  EXPECT_EQ(sim.teamContacts().robotContacts, 0);
  EXPECT_TRUE(std::isnan(sim.teamContacts().minChassisDistance));  // one chassis: no pair
  WorldSnapshot snapshot;
  sim.fillSnapshot(snapshot);
  ASSERT_EQ(snapshot.obstacleLastContact.size(), 2u);
  EXPECT_LT(snapshot.obstacleLastContact[0], 0.0);
  EXPECT_GT(snapshot.obstacleLastContact[1], 0.0);
}

// Each robot's record carries its own period's contact time, back to none once the
// contact is over: robot 2 leaves the world while the two are jammed.
TEST(ContactLog, ARobotsRecordShowsItsContactEndingWithIt) {
  Simulation sim(swap(false));
  int jammedSamples = 0, freeSamples = 0;
  while (sim.advance()) {
    const SampleRecord& rec = sim.lastRecord();
    if (rec.robots[0].contactTime > 0.0) ++jammedSamples;
    if (jammedSamples > 10 && sim.seams().robots[1].present) {
      sim.seams().robots[1].present = false;
      sim.seams().topologyChanged = true;
    }
    if (!sim.seams().robots[1].present && rec.t > 0.0) {
      // The first sample after the removal still carries the period before it.
      if (freeSamples++ > 1) {
        EXPECT_EQ(rec.robots[0].contactTime, 0.0) << "at t = " << rec.t;
        EXPECT_EQ(rec.robots[0].contactsStarted, 0) << "at t = " << rec.t;
      }
    }
  }
  EXPECT_GT(jammedSamples, 10);
  EXPECT_GT(freeSamples, 10);
}

TEST(ContactLog, SamplesCarryThePeriodsContactsAndTheirSumIsTheTotal) {
  Simulation sim(swap(false));
  std::int64_t started = 0;
  double time = 0.0;
  while (sim.advance()) {
    started += sim.lastRecord().team.contactsStarted;
    time += sim.lastRecord().team.contactTime;
    EXPECT_EQ(sim.lastRecord().robots[0].contactsStarted, sim.lastRecord().team.contactsStarted);
    // Two chassis: each one's nearest is the other, at the team's minimum.
    EXPECT_EQ(sim.lastRecord().robots[0].nearestChassis, sim.lastRecord().team.minChassisDistance);
    EXPECT_EQ(sim.lastRecord().robots[1].nearestChassis, sim.lastRecord().team.minChassisDistance);
  }
  // The last period's contacts come after the last sample: the run's totals hold them.
  EXPECT_LE(started, sim.teamContacts().contacts);
  EXPECT_GE(started, sim.teamContacts().contacts - 1);
  EXPECT_NEAR(time, sim.teamContacts().contactTime, sim.def().controllerPeriod() + 1e-9);
}
