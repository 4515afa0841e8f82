#include "cli_support.hpp"

#include <cstdio>
#include <iostream>

namespace formsim::app {

std::optional<scenarios::ScenarioDef> loadAndReport(const std::string& path,
                                                    const std::vector<std::string>& overrides,
                                                    std::vector<std::string>* warnings) {
  scenarios::LoadResult result = scenarios::loadScenarioFile(path, overrides);
  int errors = 0;
  for (const scenarios::Diagnostic& d : result.diagnostics) {
    std::cerr << d.format() << "\n";
    if (d.severity == scenarios::Severity::kError) {
      ++errors;
    } else if (warnings) {
      warnings->push_back(d.format());
    }
  }
  if (!result.ok()) {
    std::cerr << path << ": " << errors << (errors == 1 ? " error" : " errors") << ", nothing was run\n";
    return std::nullopt;
  }
  return std::move(result.scenario);
}

std::string formatMetres(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.5f", value);
  return buffer;
}

}  // namespace formsim::app
