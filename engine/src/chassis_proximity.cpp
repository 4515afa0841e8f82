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
  // How far past the nearest a search notes the chassis it keeps: wider keeps them valid
  // for more samples of motion, at more chassis measured each sample.
  keepWithin_ = 2.0 * maxReach_;
}

ChassisProximity::Nearest ChassisProximity::nearestKept(std::size_t i) const {
  const Kept& kept = kept_[i];
  Nearest best{std::numeric_limits<double>::infinity(), -1};
  if (kept.count < 0) return best;
  const double reach = reach_[i];
  for (int k = 0; k < kept.count; ++k) {
    const auto j = static_cast<std::size_t>(kept.robots[static_cast<std::size_t>(k)]);
    if (absent_[j]) continue;
    // The bounds of search(), kept a margin above rounding, so that a tie is measured.
    const Vec2 gap = centres_[j] - centres_[i];
    const double farEnough = best.distance + reach + reach_[j] + kBoundMargin;
    if (gap.squaredNorm() >= farEnough * farEnough) continue;
    if (separationAlongCentres(boxes_[i], boxes_[j]) - kBoundMargin >= best.distance) continue;
    const double d = boxDistance(boxes_[i], boxes_[j]);
    if (d < best.distance) best = {d, static_cast<int>(j)};
  }
  // Since the search, robot i and any other chassis each moved at most by motion_'s
  // growth, so no chassis left out is nearer than this now.
  const double othersNow = kept.others - 2.0 * (motion_ - kept.motionAtSearch) - kBoundMargin;
  if (!(best.distance < othersNow)) best = {std::numeric_limits<double>::infinity(), -1};
  return best;
}

ChassisProximity::Nearest ChassisProximity::search(std::size_t i, Kept& kept) const {
  Nearest best{std::numeric_limits<double>::infinity(), -1};
  // The chassis nearest at the last search is most often the nearest still: its distance
  // now, taken first, rules out most of the others by their bounds alone. (The search
  // below still measures every chassis that could be nearer, so the minimum is the same.)
  const int hint = kept.count > 0 ? kept.robots[0] : -1;
  // Every chassis whose bound comes within keepWithin_ of the nearest is noted for
  // nearestKept(); the bounds of the others are then all at least that far.
  Candidate noted[kNoted];  // left uninitialised: only the first notedCount are read
  int notedCount = 0;
  const auto note = [&](double bound, int j) {
    if (notedCount < kNoted) noted[notedCount] = {bound, j};  // more: none is kept
    ++notedCount;
  };
  if (hint >= 0 && static_cast<std::size_t>(hint) != i && !absent_[static_cast<std::size_t>(hint)]) {
    best = {boxDistance(boxes_[i], boxes_[static_cast<std::size_t>(hint)]), hint};
    note(best.distance, hint);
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
  Candidate waiting[kWaiting];
  int count = 0;
  const auto measure = [&](double bound, int j) {
    if (bound < best.distance + keepWithin_) note(bound, j);
    if (bound >= best.distance) return;
    const double d = boxDistance(boxes_[i], boxes_[static_cast<std::size_t>(j)]);
    if (d < best.distance) best = {d, j};
  };
  grid_.forEachOutwards(
      centres_[i],
      [&](int other) {
        const auto j = static_cast<std::size_t>(other);
        if (j == i || other == hint) return;
        const Vec2 gap = centres_[j] - centres_[i];
        const double farEnough = best.distance + keepWithin_ + reach + reach_[j] + kBoundMargin;  // inf until a first
        if (gap.squaredNorm() >= farEnough * farEnough) return;
        const double bound = separationAlongCentres(boxes_[i], boxes_[j]) - kBoundMargin;
        if (count < kWaiting) {
          waiting[count++] = {bound, other};
        } else {
          measure(bound, other);  // a crowded ring: the rest in the order found
        }
      },
      [&](double ringBound) {
        // The closest bound first (between equal bounds, the lower robot index), then the
        // rest in the order found.
        const auto closer = [](const Candidate& a, const Candidate& b) {
          return a.bound < b.bound || (!(b.bound < a.bound) && a.robot < b.robot);
        };
        std::iter_swap(waiting, std::min_element(waiting, waiting + count, closer));
        for (int k = 0; k < count; ++k) measure(waiting[k].bound, waiting[k].robot);
        count = 0;
        return ringBound - reach - maxReach_ >= best.distance + keepWithin_;
      });
  keep(kept, best, noted, notedCount);
  return best;
}

void ChassisProximity::keep(Kept& kept, const Nearest& best, const Candidate* noted, int count) const {
  kept.count = -1;
  if (best.index < 0 || count > kNoted) return;  // too many near: search again next time
  kept.motionAtSearch = motion_;
  kept.others = best.distance + keepWithin_;
  kept.robots[0] = best.index;
  kept.count = 1;
  for (int k = 0; k < count; ++k) {
    const auto [bound, j] = noted[k];
    if (j == best.index || bound >= best.distance + keepWithin_) continue;
    if (kept.count < kKept) {
      kept.robots[static_cast<std::size_t>(kept.count++)] = j;
    } else {
      kept.others = std::min(kept.others, bound);  // left out: the bound must cover it
    }
  }
}

void ChassisProximity::accountMotion() {
  // A point of a chassis moves by at most its centre's move plus its reach times the
  // change of its heading's unit vector (the chord of its turn).
  const std::size_t n = boxes_.size();
  bool arrived = lastBoxes_.size() != n;
  double moved2 = 0.0, turned2 = 0.0;
  for (std::size_t i = 0; i < n && !arrived; ++i) {
    if (absent_[i]) continue;
    arrived = lastAbsent_[i] != 0;
    const double m = (boxes_[i].centre - lastBoxes_[i].centre).squaredNorm();
    const double t = (boxes_[i].axis - lastBoxes_[i].axis).squaredNorm();
    if (!(m <= moved2)) moved2 = m;  // NaN too: it makes the motion NaN
    if (!(t <= turned2)) turned2 = t;
  }
  const double motion = std::sqrt(moved2) + maxReach_ * std::sqrt(turned2) + kBoundMargin;
  if (arrived || !std::isfinite(motion)) {
    for (Kept& kept : kept_) kept.count = -1;  // a chassis no search has seen, or a jump
  } else {
    motion_ += motion;
  }
  lastBoxes_ = boxes_;
  lastAbsent_ = absent_;
}

void ChassisProximity::place(std::size_t i, const RobotRecord& rec, const Vec2& axis) {
  absent_[i] = !rec.present;
  if (!rec.present) return;
  boxes_[i] = chassisBox(rec.pose.head<2>(), axis, length_[i], width_[i], axleOffset_[i]);
  centres_[i] = boxes_[i].centre;
}

void ChassisProximity::measure(SampleRecord& record, RobotParallel& parallel) {
  const std::size_t n = record.robots.size();
  accountMotion();
  const auto present = static_cast<int>(std::count(absent_.begin(), absent_.end(), 0));
  nearest_.resize(n);
  kept_.resize(n);
  searching_.assign(n, 0);
  // Most robots' nearest is among the chassis kept from their last search; the others
  // search the grid.
  parallel.forEach(n, [&](std::size_t i) {
    nearest_[i] = std::numeric_limits<double>::quiet_NaN();
    if (absent_[i] || present < 2) return;
    const Nearest found = nearestKept(i);
    if (found.index >= 0) {
      nearest_[i] = found.distance;
    } else {
      searching_[i] = 1;
    }
  });
  if (std::find(searching_.begin(), searching_.end(), 1) != searching_.end()) {
    // About a cell per chassis: a nearest-neighbour search then stops a ring or two out
    // in a spread team, instead of crossing rings of empty cells.
    grid_.build(centres_, absent_, std::max(4.0 * maxReach_, 0.5), 1.0);
    parallel.forEach(n, [&](std::size_t i) {
      if (searching_[i]) nearest_[i] = search(i, kept_[i]).distance;
    });
  }
  double team = present >= 2 ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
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
