#pragma once
// Schemes by name: the built-in ones (sorensen_ren, leader_follower, reference_broadcast)
// and those a program registers before it loads a scenario that names them. Each entry
// says which `[control.params]` keys it takes, with their defaults and ranges, so that the
// loader checks a scenario's parameters with located errors before the scheme sees them.

#include <formsim/engine/scheme.hpp>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace formsim::engine {

/// One key of `[control.params]`.
struct SchemeParam {
  std::string name;
  double defaultValue = 0.0;
  double min = 0.0;  ///< inclusive
  double max = 0.0;  ///< inclusive
  std::string meaning;  ///< one line, with its unit
};

/// The parameters as the scenario gives them, every declared key present.
using SchemeParams = std::map<std::string, double>;
/// Makes the scheme for one run; null for the built-in paper's scheme, which the engine
/// runs by its own code (the same equations, kept where they are fastest).
using SchemeFactory = std::function<std::shared_ptr<const Scheme>(const SchemeParams&)>;

struct SchemeEntry {
  std::string name;
  std::string summary;  ///< one line saying what it does, for a program's own listing
  std::vector<SchemeParam> params;
  SchemeFactory make;
};

/// The name of the default scheme, the paper's.
inline constexpr std::string_view kDefaultScheme = "sorensen_ren";

/// Adds a scheme; false (and nothing changed) when the name is taken or empty. Safe to
/// call from any thread; a scheme registered after a scenario was loaded affects only
/// later loads.
bool registerScheme(SchemeEntry entry);
/// The entry of that name, or null.
const SchemeEntry* findScheme(std::string_view name);
/// Every registered name, sorted.
std::vector<std::string> schemeNames();
/// The parameters with every default filled in where `given` lacks a key.
SchemeParams withDefaults(const SchemeEntry& entry, const SchemeParams& given);

}  // namespace formsim::engine
