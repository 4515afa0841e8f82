// Collisions and the safety layer inside the step: Box2D's steps with their contact
// events, what the layer senses and how it changes a robot's command, and the run's
// contact and safety summaries.
#include "feedback_linearisation.hpp"
#include "simulation_state.hpp"

#include <box2d/box2d.h>

namespace formsim::engine {

std::vector<int> robotIdsOf(const std::vector<RobotDef>& robots) {
  std::vector<int> ids;
  ids.reserve(robots.size());
  for (const RobotDef& r : robots) ids.push_back(r.id);
  return ids;
}

void Simulation::State::stepPhysics() {
  physics.step(def.physicsStep);
  ++step;
  contacts.afterStep(static_cast<double>(step) * def.physicsStep, sample, def.physicsStep, events);
}

void Simulation::State::senseForSafety() {
  // The true hand points and their velocities: what the others' range sensors measure,
  // whatever the communication graph says.
  sensed.resize(robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotTypeDef& type = def.robots[i].type;
    const Vec2 hand = handPoint(axlePoseOf(bodies[i], type.axleOffset), type.handOffset);
    const b2Vec2 v = bodies[i]->GetLinearVelocityFromWorldPoint(
        b2Vec2(static_cast<float>(hand.x()), static_cast<float>(hand.y())));
    sensed[i] = {hand, {v.x, v.y}, seams.robots[i].present, inTeam(static_cast<int>(i))};
  }
  safety->sense(sensed);
}

Vec2 Simulation::State::filterCommand(std::size_t i, const Vec2& nominal) {
  const bool settled = static_cast<double>(sample) * period() >= def.settleTime;
  return safety->filter(static_cast<int>(i), nominal, settled);
}

ContactSummary Simulation::teamContacts() const {
  ContactSummary out = state_->contacts.team();
  out.minChassisDistance = state_->proximity.teamMinimum();
  return out;
}

ContactSummary Simulation::robotContacts(int robotIndex) const {
  ContactSummary out = state_->contacts.robot(robotIndex);
  out.minChassisDistance = state_->proximity.robotMinimum(robotIndex);
  return out;
}

std::optional<SafetySummary> Simulation::safetySummary(int robotIndex) const {
  if (!state_->safety) return std::nullopt;
  return state_->safety->summary(robotIndex);
}

}  // namespace formsim::engine
