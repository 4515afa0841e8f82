#pragma once
// The reader of [[expect]] entries (docs/expectations.md), called by loader.cpp after
// [[faults]] and [recovery], whose ids and hold time it needs.

#include "section_readers.hpp"
#include "toml_reader.hpp"

#include <formsim/engine/simulation_def.hpp>
#include <formsim/faults/fault_def.hpp>
#include <formsim/scenarios/expectation.hpp>

#include <vector>

namespace formsim::scenarios {

/// Every [[expect]] entry, in file order, checked against the team, the faults and the
/// run's duration. `recovery.holdTime` is the default hold of a recovery expectation.
std::vector<ExpectationDef> readExpectations(TableReader& root, const TeamIndex& team,
                                             const engine::SimulationDef& sim,
                                             const std::vector<faults::FaultDef>& faults,
                                             const faults::RecoveryDef& recovery);

}  // namespace formsim::scenarios
