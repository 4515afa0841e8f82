#pragma once
// The schemes formsim ships, each in its own file of this folder; registered by name in
// scheme_registry.cpp. docs/schemes.md gives their equations and sources.

#include <formsim/engine/scheme.hpp>
#include <formsim/engine/scheme_registry.hpp>

namespace formsim::engine {

/// The paper's scheme through the interface: eq. 3 and eq. 4 by the same functions the
/// engine's built-in path calls (estimator.hpp, controller.hpp). The engine runs the
/// default scheme by its own code; this one proves the interface carries it whole (its
/// records equal the built-in ones, bit for bit) and is the worked example of a scheme.
class SorensenRenScheme : public Scheme {
 public:
  std::string name() const override { return "sorensen_ren"; }
  MessageLayout layout() const override;
  void start(const RobotStart& robot, std::span<double> state, FormationState& estimate,
             std::span<double> estimationMessage, std::span<double> controlMessage) const override;
  int stateSize() const override { return 8; }  // xi (3), xidot (3), e (2)
  void step(const RobotView& view, std::span<double> state, RobotOutput& out) const override;
};

SchemeEntry sorensenRenEntry();
SchemeEntry leaderFollowerEntry();
SchemeEntry referenceBroadcastEntry();

}  // namespace formsim::engine
