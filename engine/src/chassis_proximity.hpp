#pragma once
// How close the chassis come: at every controller sample, each present robot's distance
// to the nearest other chassis (box to box), found through a grid of chassis centres so
// that a sample costs about O(n), and the run's minimum for each robot and the team.

#include "chassis_geometry.hpp"
#include "neighbour_grid.hpp"
#include "robot_parallel.hpp"

#include <formsim/engine/records.hpp>
#include <formsim/engine/simulation_def.hpp>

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

 private:
  struct Nearest {
    double distance;  // m, box to box
    int index;        // the robot, -1 for none
  };
  /// Robot i's nearest chassis; `hint` is a robot to measure first (-1: none).
  Nearest nearestTo(std::size_t i, int hint) const;

  std::vector<double> length_, width_, axleOffset_, reach_;  // per robot; reach = circumradius
  std::vector<double> nearest_;  // per robot: the last measure's distance, NaN when not measured
  std::vector<int> nearestIndex_;  // per robot: the robot it found nearest, -1 for none
  double maxReach_ = 0.0;
  NeighbourGrid grid_;
  std::vector<OrientedBox> boxes_;
  std::vector<Vec2> centres_;
  std::vector<char> absent_;
  std::vector<double> robotMin_;
  double teamMin_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace formsim::engine
