#include "core/scene_picking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formsim::play {

namespace {

double distanceToSegment(const engine::Vec2& p, const engine::Vec2& a, const engine::Vec2& b) {
  const engine::Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * d)).norm();
}

// The drawn shape of a link: a straight control link, or an estimation link bowed to
// the right of its direction by 0.16 of its length at the middle (a quadratic Bezier).
double distanceToLink(const engine::Vec2& p, const engine::Vec2& a, const engine::Vec2& b,
                      bool bowed) {
  if (!bowed) return distanceToSegment(p, a, b);
  const engine::Vec2 d = b - a;
  const engine::Vec2 right(d.y(), -d.x());
  const engine::Vec2 control = 0.5 * (a + b) + 0.16 * right;
  constexpr int kPieces = 16;
  double best = std::numeric_limits<double>::infinity();
  engine::Vec2 previous = a;
  for (int k = 1; k <= kPieces; ++k) {
    const double t = static_cast<double>(k) / kPieces;
    const engine::Vec2 q = (1 - t) * (1 - t) * a + 2 * (1 - t) * t * control + t * t * b;
    best = std::min(best, distanceToSegment(p, previous, q));
    previous = q;
  }
  return best;
}

}  // namespace

engine::Vec2 chassisCentre(const engine::SnapshotRobot& r) {
  return r.pose.head<2>() - r.axleOffset * engine::Vec2(std::cos(r.pose.z()), std::sin(r.pose.z()));
}

Pick pickAt(const engine::WorldSnapshot& snapshot, const engine::Vec2& point,
            const PickOptions& options) {
  Pick out;
  if (options.referenceRadius > 0.0 &&
      (point - snapshot.reference.xi.head<2>()).norm() <= options.referenceRadius) {
    out.kind = Pick::Kind::kReference;
    return out;
  }
  // A robot under the point, the nearest if bodies overlap.
  double bestRobot = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < snapshot.robots.size(); ++i) {
    const engine::SnapshotRobot& r = snapshot.robots[i];
    if (!r.present) continue;
    const engine::Vec2 c = chassisCentre(r);
    const double cs = std::cos(r.pose.z()), sn = std::sin(r.pose.z());
    const engine::Vec2 d = point - c;
    const double along = cs * d.x() + sn * d.y(), across = -sn * d.x() + cs * d.y();
    if (std::abs(along) <= 0.5 * r.length + options.tolerance &&
        std::abs(across) <= 0.5 * r.width + options.tolerance && d.norm() < bestRobot) {
      bestRobot = d.norm();
      out.kind = Pick::Kind::kRobot;
      out.robot = static_cast<int>(i);
    }
  }
  if (out.kind == Pick::Kind::kRobot || !options.links) return out;

  // Else the nearest link within the tolerance; control links are drawn on top.
  double bestLink = options.tolerance;
  const int n = static_cast<int>(snapshot.robots.size());
  for (const engine::SnapshotEdge& e : snapshot.edges) {
    if (e.from < 0 || e.to < 0 || e.from >= n || e.to >= n || e.from == e.to) continue;
    const engine::SnapshotRobot& from = snapshot.robots[e.from];
    const engine::SnapshotRobot& to = snapshot.robots[e.to];
    if (!from.present || !to.present) continue;
    const bool estimation = e.graph == engine::GraphKind::kEstimation;
    const double d = distanceToLink(point, chassisCentre(from), chassisCentre(to), estimation);
    if (d < bestLink || (d == bestLink && !estimation && out.kind == Pick::Kind::kLink)) {
      bestLink = d;
      out.kind = Pick::Kind::kLink;
      out.link = {from.id, to.id, e.graph};
    }
  }
  return out;
}

}  // namespace formsim::play
