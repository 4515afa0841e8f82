#include "diagnostic_sink.hpp"

#include <algorithm>
#include <tuple>

namespace formsim::scenarios {

void DiagnosticSink::error(const toml::source_region& where, std::string keyPath,
                           std::string message) {
  add(Severity::kError, locate(where), std::move(keyPath), std::move(message));
}

void DiagnosticSink::warning(const toml::source_region& where, std::string keyPath,
                             std::string message) {
  add(Severity::kWarning, locate(where), std::move(keyPath), std::move(message));
}

void DiagnosticSink::add(Severity severity, SourceLocation where, std::string keyPath,
                         std::string message) {
  if (severity == Severity::kError) {
    ++errorCount_;
  }
  diagnostics_.push_back(
      Diagnostic{severity, std::move(where), std::move(keyPath), std::move(message)});
}

SourceLocation DiagnosticSink::locate(const toml::source_region& where) const {
  if (where.path && *where.path == kOverrideSource) {
    return SourceLocation{std::string(kOverrideSource), 0, 0};
  }
  SourceLocation out;
  out.file = where.path ? *where.path : file_;
  out.line = static_cast<int>(where.begin.line);
  out.column = out.line > 0 ? static_cast<int>(where.begin.column) : 0;
  return out;
}

std::vector<Diagnostic> DiagnosticSink::takeSorted() {
  // The scenario file first, in line order (whole-file messages, line 0, lead), then the
  // overrides in the order they were reported.
  std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     const bool aOverride = a.where.file == kOverrideSource;
                     const bool bOverride = b.where.file == kOverrideSource;
                     return std::tie(aOverride, a.where.line, a.where.column) <
                            std::tie(bOverride, b.where.line, b.where.column);
                   });
  errorCount_ = 0;
  return std::move(diagnostics_);
}

}  // namespace formsim::scenarios
