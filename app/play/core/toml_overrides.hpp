#pragma once
// The command line's --set key.path=value, applied to a parsed scenario tree the way the
// scenario loader applies it (scenarios/src/overrides.cpp): the saved scenario of a live
// run must hold the values the run used. The overrides were checked when the scenario
// loaded, so a failure here only says which one did not apply.

#include <toml++/toml.h>

#include <span>
#include <string>

namespace formsim::play {

/// Applies each "key.path=value" in order: segments split on '.', an integer segment
/// indexes an array (its size appends), the value read as TOML or else taken as a plain
/// string, missing tables created. False with `error` at the first that cannot apply.
bool applyOverrides(toml::table& root, std::span<const std::string> overrides, std::string& error);

}  // namespace formsim::play
