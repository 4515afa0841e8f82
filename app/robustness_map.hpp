#pragma once
// The robustness map of a sweep: a heat map of the pass rate per cell of two axes, with
// axis labels, the count of runs per cell and a colour legend, written as PNG with libpng
// and FreeType (DejaVu Sans). Built only when both are found; otherwise the sweep says
// the map was skipped.

#include <formsim/scenarios/sweep.hpp>

#include <string>

namespace formsim::app {

/// False, with `error` set, when the map cannot be drawn (no font, no libpng in this
/// build, a write error).
bool writeRobustnessMap(const scenarios::RobustnessCells& cells, const std::string& title,
                        const std::string& pngPath, std::string& error);

}  // namespace formsim::app
