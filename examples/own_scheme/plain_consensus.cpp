#include "plain_consensus.hpp"

#include <memory>

namespace {

using formsim::engine::FormationState;
using formsim::engine::Vec2;
namespace engine = formsim::engine;

class PlainConsensus : public engine::Scheme {
 public:
  explicit PlainConsensus(double gamma) : gamma_(gamma) {}
  std::string name() const override { return "plain_consensus"; }
  // Its estimate (x, y, theta) on the estimation graph; a byzantine leader falsifies it.
  engine::MessageLayout layout() const override { return {.estimationSize = 3, .controlSize = 0, .estimateField = 0}; }
  int stateSize() const override { return 3; }  // its estimate, carried from sample to sample

  void start(const engine::RobotStart& robot, std::span<double> state, FormationState& estimate,
             std::span<double> estimationMessage, std::span<double>) const override {
    estimate = engine::wrapState(robot.def->initialEstimate);
    for (int k = 0; k < 3; ++k) state[k] = estimationMessage[k] = estimate[k];
  }

  void step(const engine::RobotView& view, std::span<double> state, engine::RobotOutput& out) const override {
    const FormationState xi(state[0], state[1], state[2]);
    FormationState pull = FormationState::Zero();
    int heard = 0;
    for (const engine::ReceivedMessage& m : view.estimation) {
      if (!m.fresh) continue;  // only what arrived this sample
      pull += engine::stateDifference(FormationState(m.payload[0], m.payload[1], m.payload[2]), xi);
      ++heard;
    }
    if (view.reference) {  // a leader: the reference is one more neighbour
      pull += engine::stateDifference(view.reference->xi, xi);
      ++heard;
    }
    const double period = view.sim->controllerPeriod();
    const FormationState rate = heard > 0 ? FormationState(gamma_ * pull / heard) : FormationState::Zero();
    const FormationState next = engine::wrapState(xi + period * rate);
    for (int k = 0; k < 3; ++k) state[k] = out.estimationMessage[k] = next[k];

    out.estimate = xi;
    out.estimateRate = rate;
    out.isolated = heard == 0;
    out.desiredPoint = xi.head<2>() + engine::rotation(xi.z()) * view.def->offset;
    out.mode = engine::CommandMode::kHandPoint;
    out.command = -view.def->alpha * (view.handPoint - out.desiredPoint);
  }

 private:
  double gamma_;
};

}  // namespace

bool registerPlainConsensus() {
  return engine::registerScheme({"plain_consensus",
                                 "first-order consensus on the frame, slot tracking without feed-forward",
                                 {{"gamma", 1.0, 0.0, 100.0, "1/s, consensus gain"}},
                                 [](const engine::SchemeParams& p) -> std::shared_ptr<const engine::Scheme> {
                                   return std::make_shared<PlainConsensus>(p.at("gamma"));
                                 }});
}
