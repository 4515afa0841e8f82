// The record of a controller sample (docs/spec.md, section 6): each robot's, written by
// the robot's own pass; the team's maxima and contacts; then what is worked out from the
// record alone (the formation error over pairs, the chassis' distances, the run's
// metrics), which a lock-step sample does while the physics steps.
#include <formsim/engine/angle.hpp>
#include "feedback_linearisation.hpp"
#include "simulation_state.hpp"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace formsim::engine {

namespace {

struct PairErrorSum {
  double sum = 0.0;
  int count = 0;
};

// The formation error's terms |distance - desired| of the pairs whose robots are both in
// the team, added in pair order (so the mean has the same bits for any thread count).
// The sum is a chain, each addition waiting on the last; the roots are not: two pairs
// share one SSE2 root, correctly rounded as std::sqrt is, and the processor works out the
// next pairs' roots while the chain goes on. The bits are those of one pair at a time.
PairErrorSum sumPairErrors(const std::vector<FormationPair>& pairs, const std::vector<RecordRow>& rows) {
  PairErrorSum total;
  const auto add = [&total, &rows](const FormationPair& p, double distance) {
    if (!rows[p.a].alive || !rows[p.b].alive) return;
    total.sum += std::abs(distance - p.desiredDistance);
    ++total.count;
  };
  const auto gap = [&rows](const FormationPair& p) { return Vec2(rows[p.a].handPoint - rows[p.b].handPoint); };
  std::size_t k = 0;
#if defined(__SSE2__)
  for (; k + 2 <= pairs.size(); k += 2) {
    const Vec2 first = gap(pairs[k]), second = gap(pairs[k + 1]);
    const __m128d dx = _mm_set_pd(second.x(), first.x()), dy = _mm_set_pd(second.y(), first.y());
    alignas(16) double distance[2];
    _mm_store_pd(distance, _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy))));
    add(pairs[k], distance[0]);
    add(pairs[k + 1], distance[1]);
  }
#endif
  for (; k < pairs.size(); ++k) add(pairs[k], gap(pairs[k]).norm());
  return total;
}

}  // namespace

void Simulation::State::recordSample() {
  const RecordFrame frame = recordRobots();
  recordTeam();
  recordTeamFromRecord(frame);
  proximity.publish(record, parallel);
}

Simulation::State::RecordFrame Simulation::State::recordRobots() {
  const RecordFrame frame = beginRecord();
  parallel.forEach(robots.size(), [&](std::size_t i) { recordRobot(i, frame); });
  return frame;
}

Simulation::State::RecordFrame Simulation::State::beginRecord() {
  const double t = static_cast<double>(sample) * period();
  record.sample = sample;
  record.t = t;
  record.reference = reference;
  return {rotation(reference.xi.z()), t >= def.settleTime};
}

void Simulation::State::recordTeam() {
  // The team's maxima in robot order, on one thread.
  TeamSample team;
  for (const RecordRow& row : recordRows) {
    if (!row.alive) continue;
    team.estimationError = std::max(team.estimationError, row.estimationError);
    team.estimationErrorRad = std::max(team.estimationErrorRad, std::abs(row.estimationErrorRad));
    team.trackingError = std::max(team.trackingError, row.trackingError);
    ++team.liveRobots;
  }
  record.team = team;
  contacts.fillSample(record);  // contacts of the period before t
}

void Simulation::State::recordTeamFromRecord(const RecordFrame& frame) {
  const PairErrorSum pairSum = sumPairErrors(pairs, recordRows);
  TeamSample& team = record.team;
  team.formationError = pairSum.count > 0 ? pairSum.sum / pairSum.count : 0.0;
  proximity.measure(record, parallel);  // the chassis' distances at t
  if (team.liveRobots > 0) {
    for (Metric m : kAllMetrics) teamMetrics[static_cast<int>(m)].add(team.value(m), frame.settled);
  }
}

void Simulation::State::recordRobot(std::size_t i, const RecordFrame& frame) {
  RobotRuntime& r = robots[i];
  const RobotDef& robotDef = def.robots[i];
  RobotRecord& rec = record.robots[i];
  const double d = robotDef.type.handOffset;
  rec.role = r.role;
  rec.alive = inTeam(static_cast<int>(i));
  rec.present = seams.robots[i].present;
  rec.isolated = isolatedNow[i] && rec.alive;
  rec.pose = axlePoseOf(chassis[i], robotDef.type.axleOffset);
  const Vec2 axis = headingAxis(rec.pose.z());
  rec.handPoint = handPoint(rec.pose.head<2>(), axis, d);
  proximity.place(i, rec, axis);
  rec.odometryPose = r.sensedPose;
  rec.odometryHandPoint = handPoint(r.sensedPose.head<2>(), r.sensedAxis, d);
  rec.estimate = onRobotClocks ? estimateAtRecord(i) : r.xi;
  rec.estimateRate = r.xidot;
  rec.trueDesiredPoint = reference.xi.head<2>() + frame.referenceRotation * robotDef.offset;
  rec.estimationError = (reference.xi.head<2>() - rec.estimate.head<2>()).norm();
  rec.estimationErrorRad = wrapAngle(reference.xi.z() - rec.estimate.z());
  rec.trackingError = (rec.handPoint - rec.trueDesiredPoint).norm();
  for (int w = 0; w < 2; ++w) {
    rec.wheelSpeed[w] = r.wheels[w].spin * r.drive->wheelRadius;
    rec.wheelSlip[w] = r.slip[w];
  }
  recordRows[i] = {rec.handPoint,     rec.estimationError, rec.estimationErrorRad, rec.trackingError,
                   rec.alive, !rec.present || nonFiniteQuantity(rec) == nullptr};
  if (!rec.alive) return;
  r.metrics[0].add(rec.estimationError, frame.settled);
  r.metrics[1].add(rec.estimationErrorRad, frame.settled);
  r.metrics[2].add(rec.trackingError, frame.settled);
}

}  // namespace formsim::engine
