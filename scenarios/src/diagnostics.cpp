#include <formsim/scenarios/diagnostics.hpp>

#include <algorithm>

namespace formsim::scenarios {

std::string Diagnostic::format() const {
  // Parts that are unknown are left out rather than printed as zeros, so that editors which
  // jump to "file:line:column" are not sent to line 0.
  std::string out = where.file.empty() ? std::string("<scenario>") : where.file;
  if (where.line > 0) {
    // Appended piece by piece: GCC 12 gives a false -Wrestrict on ":" + std::to_string().
    out += ':';
    out += std::to_string(where.line);
    if (where.column > 0) {
      out += ':';
      out += std::to_string(where.column);
    }
  }
  out += severity == Severity::kError ? ": error: " : ": warning: ";
  if (!keyPath.empty()) {
    out += keyPath + ": ";
  }
  out += message;
  return out;
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::kError; });
}

}  // namespace formsim::scenarios
