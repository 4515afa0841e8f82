// The record of a controller sample (docs/spec.md, section 6): each robot's, written by
// the robot's own pass; the team's maxima and contacts; then what is worked out from the
// record alone (the formation error over pairs, the chassis' distances, the run's
// metrics), which a lock-step sample does while the physics steps.
#include <formsim/engine/angle.hpp>
#include "feedback_linearisation.hpp"
#include "simulation_state.hpp"

#include <algorithm>
#include <cmath>

namespace formsim::engine {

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
  // Each pair's error on the robot threads (the reads are scattered over the team), then
  // their sum in pair order on this one, so the mean has the same bits for any count.
  pairErrors.resize(pairs.size());
  parallel.forEach(pairs.size(), [this](std::size_t k) {
    const FormationPair& p = pairs[k];
    const RecordRow &a = recordRows[p.a], &b = recordRows[p.b];
    pairErrors[k] = a.alive && b.alive ? std::abs((a.handPoint - b.handPoint).norm() - p.desiredDistance) : -1.0;
  });
  double pairSum = 0.0;
  int pairCount = 0;
  for (const double error : pairErrors) {
    if (error < 0.0) continue;
    pairSum += error;
    ++pairCount;
  }
  TeamSample& team = record.team;
  team.formationError = pairCount > 0 ? pairSum / pairCount : 0.0;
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
  rec.odometryHandPoint = handPoint(r.sensedPose, d);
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
