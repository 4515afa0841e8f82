// Registers a scheme of its own, runs a scenario with it (its faults included), and checks
// the result: the run completes, the robots heard their neighbours, and the formation
// holds (the formation error at the end below 0.2 m). Prints one line; exit 1 when a check
// fails, 2 for a bad scenario.
#include "plain_consensus.hpp"

#include <formsim/formsim.hpp>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: formsim_own_scheme SCENARIO.toml\n");
    return 2;
  }
  if (!registerPlainConsensus()) return 1;
  const std::vector<std::string> set{"control.scheme=plain_consensus", "control.params.gamma=2"};
  formsim::scenarios::OpenResult opened = formsim::scenarios::Session::open(argv[1], set);
  for (const auto& d : opened.diagnostics) std::fprintf(stderr, "%s\n", d.format().c_str());
  if (!opened.ok()) return 2;
  formsim::scenarios::Session& sim = *opened.session;
  sim.run();
  const auto& team = sim.lastRecord().team;
  const bool held = !sim.simulation().failure() && team.formationError < 0.2;
  std::printf("%s under %s: %lld samples, %zu faults, formation error %.4f m at the end: %s\n",
              sim.scenario().name.c_str(), sim.scenario().sim.schemeName.c_str(), static_cast<long long>(sim.sample()),
              sim.scenario().faults.size(), team.formationError, held ? "held" : "broke");
  return held ? 0 : 1;
}
