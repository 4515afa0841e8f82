#pragma once
// `include = "profiles/x.toml"` (or an array of such names) at the top of a scenario: the
// tables of a profile file, shared by several scenarios, fill in what the scenario leaves
// out. Names resolve relative to the folder of the file that includes them; the including
// file's own keys win, tables merge key by key, and among several profiles a later one
// wins over an earlier one. A profile may include others; a cycle is an error. Every
// diagnostic about a key that came from a profile is located in the profile and says
// where it was included (docs/scenario-reference.md, "Profiles").

#include "diagnostic_sink.hpp"

#include <toml++/toml.h>
#include <string>
#include <vector>

namespace formsim::scenarios {

/// Replaces `root`'s `include` by the contents of the files it names. `sourceName` is the
/// file `root` was parsed from. Problems go to `sink`, which learns where each profile was
/// included, so that its later messages say so too.
/// Returns the profile files read, each once, as they were named.
std::vector<std::string> resolveIncludes(toml::table& root, const std::string& sourceName, DiagnosticSink& sink);

}  // namespace formsim::scenarios
