#include "expectation_report.hpp"

#include "exit_codes.hpp"

namespace formsim::app {

std::string formatMeasured(const std::optional<double>& value) {
  if (!value) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", *value);
  return text;
}

std::string formatMargin(const std::optional<double>& margin) {
  if (!margin) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%+.6g", *margin);
  return text;
}

const char* verdictWord(const scenarios::ExpectationResult& result) {
  return result.skipped ? "skip" : result.passed ? "pass" : "FAIL";
}

namespace {
std::string describe(const scenarios::ExpectationResult& r) {
  std::string text = r.name + ": measured " + formatMeasured(r.value) + ", threshold " + formatMeasured(r.threshold) +
                     ", margin " + formatMargin(r.margin);
  if (r.robot) text += " (robot " + std::to_string(*r.robot) + ")";
  if (!r.note.empty()) text += "; " + r.note;
  return text;
}
}  // namespace

void printExpectations(std::span<const scenarios::ExpectationResult> results, std::FILE* out) {
  if (results.empty()) return;
  std::fprintf(out, "  expectations:\n");
  for (const scenarios::ExpectationResult& r : results)
    std::fprintf(out, "    %s  %s\n", verdictWord(r), describe(r).c_str());
}

int reportFailedExpectations(const std::string& scenarioPath, std::span<const scenarios::ExpectationResult> results) {
  int failed = 0;
  for (const scenarios::ExpectationResult& r : results) {
    if (r.passed) continue;
    std::fprintf(stderr, "formsim run: %s: expectation failed: %s\n", scenarioPath.c_str(), describe(r).c_str());
    ++failed;
  }
  return failed > 0 ? kExitFailure : kExitOk;
}

}  // namespace formsim::app
