// The check that stops a run whose state overflowed: run once per controller sample, on
// the values that are recorded, before they reach the outputs or the physics.
#include <formsim/engine/records.hpp>

#include <cmath>
#include <initializer_list>
#include <sstream>

namespace formsim::engine {

namespace {

bool allFinite(std::initializer_list<double> values) {
  for (const double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

const char* nonFiniteQuantity(const RobotRecord& r) {
  if (!allFinite({r.pose.x(), r.pose.y(), r.pose.z()})) return "pose";
  if (!allFinite({r.odometryPose.x(), r.odometryPose.y(), r.odometryPose.z()})) return "odometry pose";
  if (!allFinite({r.estimate.x(), r.estimate.y(), r.estimate.z()})) return "estimate xi";
  if (!allFinite({r.estimateRate.x(), r.estimateRate.y(), r.estimateRate.z()})) return "estimate rate xidot";
  if (!allFinite({r.desiredPoint.x(), r.desiredPoint.y()})) return "desired point";
  if (!allFinite({r.command.x(), r.command.y()})) return "command u";
  if (!allFinite({r.estimationError, r.estimationErrorRad, r.trackingError})) return "estimation or tracking error";
  if (!allFinite({r.wheelSpeed[0], r.wheelSpeed[1], r.wheelSlip[0], r.wheelSlip[1]})) return "wheel speed";
  return nullptr;
}

std::string SimulationFailure::message() const {
  std::ostringstream text;
  text << (robotId >= 0 ? "robot " + std::to_string(robotId) : std::string("the reference xi_d")) << ": the "
       << quantity << " is not a finite number at sample " << sample << " (t = " << t
       << " s); a gain or speed this large makes the scheme overflow";
  return text.str();
}

std::optional<SimulationFailure> firstNonFinite(const SampleRecord& record, const std::vector<char>& checked) {
  SimulationFailure failure;
  failure.sample = record.sample;
  failure.t = record.t;
  const ReferenceSample& ref = record.reference;
  if (!allFinite({ref.xi.x(), ref.xi.y(), ref.xi.z(), ref.xidot.x(), ref.xidot.y(), ref.xidot.z()})) {
    failure.quantity = "reference";
    return failure;
  }
  for (std::size_t i = 0; i < record.robots.size(); ++i) {
    if (!checked[i]) continue;
    if (const char* quantity = nonFiniteQuantity(record.robots[i])) {
      failure.robotId = record.robots[i].id;
      failure.quantity = quantity;
      return failure;
    }
  }
  return std::nullopt;
}

}  // namespace formsim::engine
