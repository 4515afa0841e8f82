#include <formsim/engine/angle.hpp>
#include <formsim/engine/formation_state.hpp>

#include <cmath>

namespace formsim::engine {

FormationState stateDifference(const FormationState& a, const FormationState& b) {
  return {a.x() - b.x(), a.y() - b.y(), wrapAngle(a.z() - b.z())};
}

FormationState wrapState(const FormationState& state) {
  return {state.x(), state.y(), wrapAngle(state.z())};
}

Eigen::Matrix2d rotation(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

}  // namespace formsim::engine
