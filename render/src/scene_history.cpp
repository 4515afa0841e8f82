#include <formsim/render/scene_history.hpp>

#include <algorithm>

namespace formsim::render {

void SceneHistory::clear() {
  history_ = {};
  trails_.clear();
  trailTimes_.clear();
}

void SceneHistory::record(const engine::WorldSnapshot& snapshot) {
  const double t = snapshot.t;
  if (!history_.t.empty() && t <= history_.t.back()) {
    return;
  }
  history_.t.push_back(t);
  history_.formationError.push_back(snapshot.team.formationError);
  history_.estimationError.push_back(snapshot.team.estimationError);

  trails_.resize(snapshot.robots.size());
  trailTimes_.resize(snapshot.robots.size());
  for (std::size_t i = 0; i < snapshot.robots.size(); ++i) {
    auto& points = trails_[i];
    auto& times = trailTimes_[i];
    const auto& robot = snapshot.robots[i];
    // A robot that is gone, or dead and standing still, leaves its trail as it was.
    if (robot.present &&
        (robot.alive || points.empty() || (points.back() - robot.handPoint).norm() > 1e-9)) {
      points.push_back(robot.handPoint);
      times.push_back(t);
    }
    // Drop what is older than the trail length, in one move when enough has aged out.
    const auto keepFrom = std::lower_bound(times.begin(), times.end(), t - trailSeconds_);
    const auto drop = keepFrom - times.begin();
    if (drop > 0 && (drop > 64 || static_cast<std::size_t>(drop) * 8 > times.size())) {
      times.erase(times.begin(), keepFrom);
      points.erase(points.begin(), points.begin() + drop);
    }
  }
}

}  // namespace formsim::render
