#pragma once
// Command-line overrides (`--set key.path=value`), applied to the parsed tree before it is
// checked, so that an overridden value is checked exactly like one written in the file.
// Public because a saved live run (formsim play) must hold the values the run used.

#include <formsim/scenarios/diagnostics.hpp>

#include <toml++/toml.h>
#include <span>
#include <string>
#include <vector>

namespace formsim::scenarios {

/// Applies each "key.path=value" in order. Path segments are split on '.'; a segment that
/// is an integer indexes an array (0-based; the array's size appends). The value is read as
/// TOML, or taken as a plain string when it is not valid TOML. Missing tables on the way are
/// created. A malformed override or a path that runs into a non-table is skipped and comes
/// back as an error with file "--set"; none come back when every override applied.
std::vector<Diagnostic> applyOverrides(toml::table& root,
                                       std::span<const std::string> overrides);

}  // namespace formsim::scenarios
