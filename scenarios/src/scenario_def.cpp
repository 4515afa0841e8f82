#include <formsim/scenarios/scenario_def.hpp>

namespace formsim::scenarios {

int ScenarioDef::robotIndex(int id) const {
  for (std::size_t i = 0; i < sim.robots.size(); ++i) {
    if (sim.robots[i].id == id) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace formsim::scenarios
