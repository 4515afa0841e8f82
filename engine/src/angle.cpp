#include <formsim/engine/angle.hpp>

#include <cmath>

namespace formsim::engine {

double foldAngle(double angle) {
  // remainder() maps to [-pi, pi]; fold -pi onto +pi so the range is half-open.
  double wrapped = std::remainder(angle, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace formsim::engine
