// Each robot's nearest chassis (engine/src/chassis_proximity.cpp): the grid search, which
// measures last sample's nearest first, gives the same bits as measuring every pair, for
// teams spread out and packed, robots of two types, robots out of the world, and chassis
// that move and turn between samples so that the nearest changes. A team that moves
// little from sample to sample is served mostly by the chassis each search kept, and
// those give the same bits too, through robots that creep closer, leave and come back,
// and jump.
#include "chassis_proximity.hpp"

#include <formsim/engine/angle.hpp>
#include <formsim/engine/random.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace formsim::engine;

namespace {

std::vector<RobotDef> twoTypes(int n) {
  std::vector<RobotDef> robots(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    robots[i].id = i + 1;
    if (i % 3 == 0) {  // a longer, narrower chassis with its axle further forward
      robots[i].type.length = 0.6;
      robots[i].type.width = 0.25;
      robots[i].type.axleOffset = 0.2;
    }
  }
  return robots;
}

// The distance to every other present chassis, the smallest: what the search must find.
double bruteNearest(const std::vector<RobotDef>& robots, const SampleRecord& record, std::size_t i) {
  const auto box = [&](std::size_t k) {
    const RobotRecord& rec = record.robots[k];
    return chassisBox(rec.pose.head<2>(), headingAxis(rec.pose.z()), robots[k].type.length, robots[k].type.width,
                      robots[k].type.axleOffset);
  };
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j != i && record.robots[j].present) best = std::min(best, boxDistance(box(i), box(j)));
  }
  return best;
}

void expectSearchMatchesEveryPair(double spacing, int threads) {
  SCOPED_TRACE("spacing " + std::to_string(spacing) + " m, " + std::to_string(threads) + " threads");
  const int n = 300;
  const std::vector<RobotDef> robots = twoTypes(n);
  ChassisProximity proximity(robots);
  RobotParallel parallel(threads);
  SampleRecord record;
  record.robots.resize(n);
  Random random = Random::stream(7, StreamPurpose::kSensorNoise, 0);
  std::vector<Eigen::Vector3d> poses(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    poses[i] = {spacing * (i % 20) + random.uniform(-0.2, 0.2) * spacing, spacing * (i / 20), random.uniform(-kPi, kPi)};
  }
  for (int sample = 0; sample < 12; ++sample) {
    for (int i = 0; i < n; ++i) {
      RobotRecord& rec = record.robots[i];
      // Each chassis drifts and turns, so that some robots' nearest changes; a few leave
      // the world for a while.
      poses[i] += Eigen::Vector3d(random.uniform(-0.3, 0.3) * spacing, random.uniform(-0.3, 0.3) * spacing,
                                  random.uniform(-0.5, 0.5));
      poses[i].z() = wrapAngle(poses[i].z());
      rec.pose = poses[i];
      rec.present = !(i % 17 == 0 && sample % 4 == 1);
      proximity.place(static_cast<std::size_t>(i), rec, headingAxis(rec.pose.z()));
    }
    proximity.measure(record, parallel);
    proximity.publish(record, parallel);
    double team = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const RobotRecord& rec = record.robots[i];
      if (!rec.present) {
        EXPECT_TRUE(std::isnan(rec.nearestChassis));
        continue;
      }
      const double expected = bruteNearest(robots, record, static_cast<std::size_t>(i));
      EXPECT_EQ(rec.nearestChassis, expected) << "robot " << i << " at sample " << sample;
      team = std::min(team, expected);
    }
    EXPECT_EQ(record.team.minChassisDistance, team) << "sample " << sample;
  }
}

TEST(ChassisProximity, TheSearchFindsTheNearestOfEveryPairBitForBit) {
  for (int threads : {1, 2}) {
    expectSearchMatchesEveryPair(2.0, threads);   // spread out: the nearest a ring or two away
    expectSearchMatchesEveryPair(0.45, threads);  // packed: many chassis within reach
  }
}

// A formation on the move: every chassis drives along at the same speed with a little
// jitter, so most samples need no search. Along the way a chassis creeps towards one it
// was not near (so its nearest changes between searches), robots leave and come back, and
// one jumps next to another.
void expectKeptMatchEveryPair(double spacing, int threads) {
  SCOPED_TRACE("spacing " + std::to_string(spacing) + " m, " + std::to_string(threads) + " threads");
  const int n = 200;
  const std::vector<RobotDef> robots = twoTypes(n);
  ChassisProximity proximity(robots);
  RobotParallel parallel(threads);
  SampleRecord record;
  record.robots.resize(n);
  Random random = Random::stream(11, StreamPurpose::kSensorNoise, 0);
  std::vector<Eigen::Vector3d> poses(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) poses[i] = {spacing * (i % 20), spacing * (i / 20), 0.1 * (i % 7)};
  const int samples = 120;
  int served = 0, searched = 0;
  for (int sample = 0; sample < samples; ++sample) {
    for (int i = 0; i < n; ++i) {
      RobotRecord& rec = record.robots[i];
      poses[i] += Eigen::Vector3d(0.01 + random.uniform(-0.002, 0.002), random.uniform(-0.002, 0.002),
                                  random.uniform(-0.02, 0.02));
      if (i == 21) poses[i].y() += 0.004 * spacing;  // creeps up on the row above
      rec.pose = poses[i];
      rec.present = !(i == 45 && sample >= 30 && sample < 50);
      proximity.place(static_cast<std::size_t>(i), rec, headingAxis(rec.pose.z()));
    }
    if (sample == 80) {  // robot 130 is carried right beside robot 64
      poses[130] = poses[64] + Eigen::Vector3d(0.0, 0.45, 0.0);
      record.robots[130].pose = poses[130];
      proximity.place(130, record.robots[130], headingAxis(poses[130].z()));
    }
    proximity.measure(record, parallel);
    proximity.publish(record, parallel);
    searched += proximity.searchedLastMeasure();
    served += n - proximity.searchedLastMeasure() - (record.robots[45].present ? 0 : 1);
    double team = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      const RobotRecord& rec = record.robots[i];
      if (!rec.present) continue;
      const double expected = bruteNearest(robots, record, static_cast<std::size_t>(i));
      ASSERT_EQ(rec.nearestChassis, expected) << "robot " << i << " at sample " << sample;
      team = std::min(team, expected);
    }
    EXPECT_EQ(record.team.minChassisDistance, team) << "sample " << sample;
  }
  // Both ways were taken, the kept chassis far more often.
  EXPECT_GT(searched, n);
  EXPECT_GT(served, 5 * searched);
}

TEST(ChassisProximity, TheKeptChassisGiveTheNearestOfEveryPairBitForBit) {
  for (int threads : {1, 2}) {
    expectKeptMatchEveryPair(2.0, threads);
    expectKeptMatchEveryPair(0.6, threads);
  }
}

}  // namespace
