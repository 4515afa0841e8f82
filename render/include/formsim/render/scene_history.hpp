#pragma once
// The parts of a picture that span time: the team's error history (for the strip chart)
// and each robot's recent hand points (trails). A snapshot may carry them itself; when
// its producer leaves them empty (the engine's fillSnapshot does), whoever draws a
// sequence of snapshots keeps them here and hands them to the drawer.

#include <formsim/engine/snapshot.hpp>

#include <vector>

namespace formsim::render {

class SceneHistory {
 public:
  explicit SceneHistory(double trailSeconds = 10.0) : trailSeconds_(trailSeconds) {}

  /// Adds the snapshot's team errors and hand points at snapshot.t; a time not later
  /// than the last one recorded is ignored.
  void record(const engine::WorldSnapshot& snapshot);
  void clear();

  const engine::MetricHistory& history() const { return history_; }
  /// Per robot index, oldest first, covering the last trailSeconds of simulated time.
  const std::vector<std::vector<engine::Vec2>>& trails() const { return trails_; }

 private:
  double trailSeconds_;
  engine::MetricHistory history_;
  std::vector<std::vector<engine::Vec2>> trails_;
  std::vector<std::vector<double>> trailTimes_;
};

}  // namespace formsim::render
