#pragma once
// Writes a scenario that replays a live run exactly: the original file, parsed again
// with toml++, with the run's --set overrides applied, its live faults appended as
// [[faults]] (times in seconds, whole controller samples), the ends set live on the
// scenario's own faults as their `duration`, the reference holds appended as
// [[trajectory.holds]], and simulation.duration cut to the time reached. The tree is
// written with toml++'s formatter, so the original comments and layout are lost; the
// file's first lines say so.

#include "core/live_session.hpp"

#include <filesystem>
#include <string>

namespace formsim::play {

/// The replay scenario as TOML text. False with `error` when the original file cannot
/// be read again.
bool liveRunToml(const LiveSession& session, std::string& text, std::string& error);
/// The same, written to `file` (through a temporary file renamed into place).
bool saveLiveRun(const LiveSession& session, const std::filesystem::path& file, std::string& error);

}  // namespace formsim::play
