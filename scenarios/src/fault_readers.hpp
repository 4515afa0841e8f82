#pragma once
// Readers of [[faults]] and [recovery]. Faults are read after the team and the graphs,
// since their targets name robots and edges that must exist.

#include "section_readers.hpp"

#include <formsim/faults/fault_def.hpp>

#include <vector>

namespace formsim::scenarios {

/// Every [[faults]] entry, each checked against the team and both graphs.
std::vector<faults::FaultDef> readFaults(TableReader& root, const TeamIndex& team,
                                         const engine::SimulationDef& sim);
/// [recovery]: the watched metric, its threshold and hold time.
faults::RecoveryDef readRecovery(TableReader& table);

}  // namespace formsim::scenarios
