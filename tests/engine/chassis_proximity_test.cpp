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

// A team of two chassis types whose poses a test moves sample by sample; measure() then
// checks every robot's nearest and the team's minimum against every pair.
struct Team {
  Team(int size, int threads, std::uint64_t seed)
      : n(size), robots(twoTypes(size)), proximity(robots), parallel(threads),
        random(Random::stream(seed, StreamPurpose::kSensorNoise, 0)), poses(static_cast<std::size_t>(size)) {
    record.robots.resize(static_cast<std::size_t>(size));
  }

  // Robot i at poses[i], in the world or not.
  void place(int i, bool present) {
    RobotRecord& rec = record.robots[i];
    rec.pose = poses[i];
    rec.present = present;
    proximity.place(static_cast<std::size_t>(i), rec, headingAxis(rec.pose.z()));
  }

  void measureAndCheck(int sample) {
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
      ASSERT_EQ(rec.nearestChassis, expected) << "robot " << i << " at sample " << sample;
      team = std::min(team, expected);
    }
    EXPECT_EQ(record.team.minChassisDistance, team) << "sample " << sample;
  }

  const int n;
  const std::vector<RobotDef> robots;
  ChassisProximity proximity;
  RobotParallel parallel;
  SampleRecord record;
  Random random;
  std::vector<Eigen::Vector3d> poses;
};

void expectSearchMatchesEveryPair(double spacing, int threads) {
  SCOPED_TRACE("spacing " + std::to_string(spacing) + " m, " + std::to_string(threads) + " threads");
  Team team(300, threads, 7);
  for (int i = 0; i < team.n; ++i) {
    team.poses[i] = {spacing * (i % 20) + team.random.uniform(-0.2, 0.2) * spacing, spacing * (i / 20),
                     team.random.uniform(-kPi, kPi)};
  }
  for (int sample = 0; sample < 12; ++sample) {
    for (int i = 0; i < team.n; ++i) {
      // Each chassis drifts and turns, so that some robots' nearest changes; a few leave
      // the world for a while.
      team.poses[i] += Eigen::Vector3d(team.random.uniform(-0.3, 0.3) * spacing,
                                       team.random.uniform(-0.3, 0.3) * spacing, team.random.uniform(-0.5, 0.5));
      team.poses[i].z() = wrapAngle(team.poses[i].z());
      team.place(i, !(i % 17 == 0 && sample % 4 == 1));
    }
    team.measureAndCheck(sample);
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
  Team team(200, threads, 11);
  const int n = team.n;
  for (int i = 0; i < n; ++i) team.poses[i] = {spacing * (i % 20), spacing * (i / 20), 0.1 * (i % 7)};
  int served = 0, searched = 0;
  for (int sample = 0; sample < 120; ++sample) {
    for (int i = 0; i < n; ++i) {
      team.poses[i] += Eigen::Vector3d(0.01 + team.random.uniform(-0.002, 0.002), team.random.uniform(-0.002, 0.002),
                                       team.random.uniform(-0.02, 0.02));
      if (i == 21) team.poses[i].y() += 0.004 * spacing;  // creeps up on the row above
      team.place(i, !(i == 45 && sample >= 30 && sample < 50));
    }
    if (sample == 80) {  // robot 130 is carried right beside robot 64
      team.poses[130] = team.poses[64] + Eigen::Vector3d(0.0, 0.45, 0.0);
      team.place(130, true);
    }
    team.measureAndCheck(sample);
    searched += team.proximity.searchedLastMeasure();
    served += n - team.proximity.searchedLastMeasure() - (team.record.robots[45].present ? 0 : 1);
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
