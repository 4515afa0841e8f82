#pragma once
// How close the chassis come: at every controller sample, each present robot's distance
// to the nearest other chassis (box to box), found through a grid of chassis centres so
// that a sample costs about O(n), and the run's minimum for each robot and the team.
// A search keeps the few chassis near the robot; while the team has moved too little
// since for any other to come nearer, the next samples measure only those.

#include "chassis_geometry.hpp"
#include "neighbour_grid.hpp"
#include "robot_parallel.hpp"

#include <formsim/engine/records.hpp>
#include <formsim/engine/simulation_def.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace formsim::engine {

class ChassisProximity {
 public:
  explicit ChassisProximity(const std::vector<RobotDef>& robots);

  /// Puts robot i's chassis where its record says (true pose and `present`), heading
  /// along `axis` (headingAxis of the pose's heading). Every robot is placed before each
  /// measure(); robots may be placed from different threads at once.
  void place(std::size_t i, const RobotRecord& rec, const Vec2& axis);

  /// Finds each placed robot's distance to the nearest other chassis, writes the team's
  /// minChassisDistance into `record` and keeps the run's minima. Robots' searches run on
  /// `parallel`'s threads (each only reads the grid); the minima are taken in order.
  void measure(SampleRecord& record, RobotParallel& parallel);

  /// Writes each robot's distance of the last measure() into its record's
  /// nearestChassis, each robot on the thread its own loops run on (robot_parallel.hpp):
  /// measure() may run on another thread, which then writes none of the robots' records.
  void publish(SampleRecord& record, RobotParallel& parallel) const;

  /// m, the run's minimum; NaN before two chassis were ever in the world.
  double teamMinimum() const { return teamMin_; }
  double robotMinimum(int index) const { return robotMin_[static_cast<std::size_t>(index)]; }
  /// How many robots searched the grid in the last measure(); the others' nearest was
  /// one of the chassis their last search kept (for tests of both ways).
  int searchedLastMeasure() const {
    return static_cast<int>(std::count(searching_.begin(), searching_.end(), 1));
  }

 private:
  /// A chassis a search has met: a lower bound on its distance (m), and the robot.
  struct Candidate {
    double bound;
    int robot;
  };
  struct Nearest {
    double distance;  // m, box to box
    int index;        // the robot, -1 for none
  };
  /// What a search of the grid leaves for the samples after it: the chassis that were
  /// near robot i, and a distance that every other chassis was at least as far as then.
  /// While no chassis has moved far enough to beat that bound, the nearest is one of the
  /// kept ones, and measuring those alone gives the same minimum as a search.
  static constexpr int kKept = 8;
  static constexpr int kNoted = 32;  // a search notes at most this many near chassis
  struct Kept {
    std::array<int, kKept> robots{};
    int count = -1;               // -1: nothing kept, search the grid
    double others = 0.0;          // m, a lower bound on the distance to every robot not kept
    double motionAtSearch = 0.0;  // motion_ when the search ran
  };
  /// Robot i's nearest among its kept chassis, or index -1 when they cannot be shown to
  /// hold the nearest any more.
  Nearest nearestKept(std::size_t i) const;
  /// Robot i's nearest chassis, from the grid; keeps the chassis near it in `kept`.
  Nearest search(std::size_t i, Kept& kept) const;
  /// Adds to motion_ how far any point of any chassis moved since the last measure(); a
  /// chassis that came into the world makes every robot search again.
  void accountMotion();
  /// Fills `kept` from a search's result and the `count` chassis it noted near.
  void keep(Kept& kept, const Nearest& best, const Candidate* noted, int count) const;

  std::vector<double> length_, width_, axleOffset_, reach_;  // per robot; reach = circumradius
  std::vector<double> nearest_;  // per robot: the last measure's distance, NaN when not measured
  std::vector<Kept> kept_;         // per robot
  std::vector<char> searching_;    // per robot: whether this measure() searches the grid
  // motion_ grows by the most any point of any chassis moved in a sample (m): between two
  // samples the distance of two chassis changes by at most twice its growth.
  double motion_ = 0.0;
  std::vector<OrientedBox> lastBoxes_;  // the boxes of the last measure()
  std::vector<char> lastAbsent_;
  double maxReach_ = 0.0;
  double keepWithin_ = 0.0;  // m
  NeighbourGrid grid_;
  std::vector<OrientedBox> boxes_;
  std::vector<Vec2> centres_;
  std::vector<char> absent_;
  std::vector<double> robotMin_;
  double teamMin_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace formsim::engine
