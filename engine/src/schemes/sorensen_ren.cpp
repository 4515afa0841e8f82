// The paper's scheme as a Scheme (builtin_schemes.hpp says why it exists beside the
// engine's own path). State: xi_i[k] and xidot_i[k-1]. Estimation messages carry
// (xi_i[k+1], xidot_i[k]), control messages e_i[k], as the paper's robots send them.
#include "builtin_schemes.hpp"

#include "../controller.hpp"
#include "../estimator.hpp"

#include <algorithm>
#include <vector>

namespace formsim::engine {

namespace {

FormationState read3(std::span<const double> from, std::size_t at) { return {from[at], from[at + 1], from[at + 2]}; }

void write3(std::span<double> to, std::size_t at, const FormationState& value) {
  for (std::size_t k = 0; k < 3; ++k) to[at + k] = value[static_cast<Eigen::Index>(k)];
}

}  // namespace

MessageLayout SorensenRenScheme::layout() const { return {.estimationSize = 6, .controlSize = 2, .estimateField = 0}; }

void SorensenRenScheme::start(const RobotStart& robot, std::span<double> state, FormationState& estimate,
                              std::span<double> estimationMessage, std::span<double> controlMessage) const {
  std::fill(state.begin(), state.end(), 0.0);
  std::fill(estimationMessage.begin(), estimationMessage.end(), 0.0);
  std::fill(controlMessage.begin(), controlMessage.end(), 0.0);
  estimate = wrapState(robot.sim->robots[static_cast<std::size_t>(robot.robot)].initialEstimate);
  write3(state, 0, estimate);
  write3(estimationMessage, 0, estimate);  // xi_i[0] and a zero rate
}

void SorensenRenScheme::step(const RobotView& view, std::span<double> state, RobotOutput& out) const {
  const FormationState xi = read3(state, 0);
  const FormationState lastRate = read3(state, 3);
  thread_local std::vector<NeighbourEstimate> estimates;
  thread_local std::vector<NeighbourError> errors;
  estimates.clear();
  errors.clear();
  for (const ReceivedMessage& m : view.estimation) {
    if (m.fresh) estimates.push_back({read3(m.payload, 0), read3(m.payload, 3), m.senderIsLeader});
  }
  for (const ReceivedMessage& m : view.control) {
    if (m.fresh) errors.push_back({Vec2(m.payload[0], m.payload[1]), m.weight});
  }
  const ReferenceSample reference = view.reference.value_or(ReferenceSample{});
  const EstimatorRate rate = estimatorRate(view.role, xi, lastRate, estimates, reference, view.sim->gamma, view.sim->isolated);
  const ControlOutput control =
      formationControl(xi, rate.xidot, view.def->offset, view.handPoint, view.def->alpha, errors);
  out.mode = CommandMode::kHandPoint;
  out.command = control.command;
  out.estimate = xi;
  out.estimateRate = rate.xidot;
  out.desiredPoint = control.desiredPoint;
  out.isolated = rate.isolated;
  const FormationState next = integrateEstimate(xi, rate.xidot, view.sim->controllerPeriod());
  write3(state, 0, next);
  write3(state, 3, rate.xidot);
  write3(out.estimationMessage, 0, next);
  write3(out.estimationMessage, 3, rate.xidot);
  out.controlMessage[0] = control.error.x();
  out.controlMessage[1] = control.error.y();
}

SchemeEntry sorensenRenEntry() {
  // The factory gives no object: the engine runs the default scheme by its own code.
  return {std::string(kDefaultScheme),
          "the paper's: extended consensus on the virtual frame (eq. 3), consensus formation control (eq. 4)",
          {},
          [](const SchemeParams&) { return std::shared_ptr<const Scheme>(); }};
}

}  // namespace formsim::engine
