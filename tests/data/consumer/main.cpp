// Loads a scenario file with formsim's library, runs it, and prints its digest and the
// verdict of its expectations: what a program embedding formsim does.
#include <formsim/scenarios/loader.hpp>
#include <formsim/scenarios/runner.hpp>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: consumer SCENARIO [key=value...]\n");
    return 2;
  }
  const std::vector<std::string> overrides(argv + 2, argv + argc);
  const formsim::scenarios::LoadResult loaded = formsim::scenarios::loadScenarioFile(argv[1], overrides);
  for (const auto& d : loaded.diagnostics) std::fprintf(stderr, "%s\n", d.format().c_str());
  if (!loaded.ok()) return 2;
  formsim::scenarios::ScenarioRunner runner(*loaded.scenario);
  const formsim::scenarios::RunReport report = runner.run({});
  if (!report.completed) {
    std::fprintf(stderr, "run failed: %s\n", report.error.c_str());
    return 1;
  }
  std::printf("%s: %lld samples, digest %s, %zu expectations, %s\n", loaded.scenario->name.c_str(),
              static_cast<long long>(runner.simulation().sample()), report.digest.c_str(),
              report.expectations.size(), report.passed() ? "all passed" : "some failed");
  return report.passed() ? 0 : 1;
}
