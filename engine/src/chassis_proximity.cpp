#include "chassis_proximity.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace formsim::engine {

namespace {
constexpr double kBoundMargin = 1e-6;  // m, far above the rounding of a bound in metres
}  // namespace

ChassisProximity::ChassisProximity(const std::vector<RobotDef>& robots) {
  for (const RobotDef& r : robots) {
    length_.push_back(r.type.length);
    width_.push_back(r.type.width);
    axleOffset_.push_back(r.type.axleOffset);
    reach_.push_back(0.5 * std::hypot(r.type.length, r.type.width));
    maxReach_ = std::max(maxReach_, reach_.back());
  }
  const std::size_t n = robots.size();
  boxes_.resize(n);
  centres_.resize(n);
  absent_.resize(n);
  robotMin_.assign(n, std::numeric_limits<double>::quiet_NaN());
}

ChassisProximity::Nearest ChassisProximity::nearestTo(std::size_t i, int hint) const {
  Nearest best{std::numeric_limits<double>::infinity(), -1};
  // The chassis nearest at the last sample is most often the nearest still: its distance
  // now, taken first, rules out most of the others by their bounds alone. (The search
  // below still measures every chassis that could be nearer, so the minimum is the same.)
  if (hint >= 0 && static_cast<std::size_t>(hint) != i && !absent_[static_cast<std::size_t>(hint)]) {
    best = {boxDistance(boxes_[i], boxes_[static_cast<std::size_t>(hint)]), hint};
  }
  const double reach = reach_[i];
  // Two lower bounds, cheap then closer: the centres' distance less both reaches (most
  // pairs stop here; compared squared, with no root), then the boxes' separation along
  // the line between them. Both are kept a margin above rounding, so that a pair whose
  // exact distance ties the best so far is still measured and the minimum's bits do not
  // depend on the order of the search. A ring's candidates wait, and the one with the
  // closest bound is measured first: most often it is the nearest, and its distance rules
  // out the rest by their bounds.
  constexpr int kWaiting = 16;
  std::array<std::pair<double, int>, kWaiting> waiting;  // (separation bound, robot)
  int count = 0;
  const auto measure = [&](double bound, int j) {
    if (bound >= best.distance) return;
    const double d = boxDistance(boxes_[i], boxes_[static_cast<std::size_t>(j)]);
    if (d < best.distance) best = {d, j};
  };
  grid_.forEachOutwards(
      centres_[i],
      [&](int other) {
        const auto j = static_cast<std::size_t>(other);
        if (j == i || other == best.index) return;
        const Vec2 gap = centres_[j] - centres_[i];
        const double farEnough = best.distance + reach + reach_[j] + kBoundMargin;  // inf until a first
        if (gap.squaredNorm() >= farEnough * farEnough) return;
        const double bound = separationAlongCentres(boxes_[i], boxes_[j]) - kBoundMargin;
        if (count < kWaiting) {
          waiting[static_cast<std::size_t>(count++)] = {bound, other};
        } else {
          measure(bound, other);  // a crowded ring: the rest in the order found
        }
      },
      [&](double ringBound) {
        // The closest bound first, then the rest in the order found.
        std::iter_swap(waiting.begin(), std::min_element(waiting.begin(), waiting.begin() + count));
        for (int k = 0; k < count; ++k) measure(waiting[k].first, waiting[k].second);
        count = 0;
        return ringBound - reach - maxReach_ >= best.distance;
      });
  return best;
}

void ChassisProximity::place(std::size_t i, const RobotRecord& rec, const Vec2& axis) {
  absent_[i] = !rec.present;
  if (!rec.present) return;
  boxes_[i] = chassisBox(rec.pose.head<2>(), axis, length_[i], width_[i], axleOffset_[i]);
  centres_[i] = boxes_[i].centre;
}

void ChassisProximity::measure(SampleRecord& record, RobotParallel& parallel) {
  const std::size_t n = record.robots.size();
  const auto present = static_cast<int>(std::count(absent_.begin(), absent_.end(), 0));
  double team = std::numeric_limits<double>::quiet_NaN();
  if (present >= 2) {
    // About a cell per chassis: a nearest-neighbour search then stops a ring or two out
    // in a spread team, instead of crossing rings of empty cells.
    grid_.build(centres_, absent_, std::max(4.0 * maxReach_, 0.5), 1.0);
    team = std::numeric_limits<double>::infinity();
  }
  nearest_.resize(n);
  nearestIndex_.resize(n, -1);
  parallel.forEach(n, [&](std::size_t i) {
    if (absent_[i] || present < 2) {
      nearest_[i] = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    const Nearest found = nearestTo(i, nearestIndex_[i]);
    nearest_[i] = found.distance;
    nearestIndex_[i] = found.index;
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (absent_[i] || present < 2) continue;
    team = std::min(team, nearest_[i]);
    if (!(robotMin_[i] <= nearest_[i])) robotMin_[i] = nearest_[i];  // NaN: the first
  }
  record.team.minChassisDistance = team;
  if (present >= 2 && !(teamMin_ <= team)) teamMin_ = team;
}

void ChassisProximity::publish(SampleRecord& record, RobotParallel& parallel) const {
  parallel.forEach(nearest_.size(), [&](std::size_t i) { record.robots[i].nearestChassis = nearest_[i]; });
}

}  // namespace formsim::engine
