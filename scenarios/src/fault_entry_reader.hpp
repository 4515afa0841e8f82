#pragma once
// One [[faults]] entry read into a FaultDef, with where it names robots, for the checks
// that can only run once every entry is read (read_faults.cpp).

#include "section_readers.hpp"

#include <formsim/faults/fault_def.hpp>

#include <optional>
#include <string>
#include <vector>

namespace formsim::scenarios {

// Where a fault names a robot, for the checks that run after every fault is read.
struct RobotSite {
  int id = 0;
  toml::source_region where;
  std::string path;
};

struct ReadFault {
  faults::FaultDef def;
  std::vector<RobotSite> robotTargets;  // the robot ids written in `targets`
  bool selectorTargets = false;         // "leaders", "random:N", ... also in `targets`
  std::optional<RobotSite> from;        // leader_switch
  std::optional<RobotSite> to;
};

/// Reads the keys of one fault of `kind` from `table` (id and kind are read by the caller)
/// and reports every problem to its sink; keys it leaves unread are for the caller to
/// report. `sim` is read: robots, graphs, duration, controller period, pose.
ReadFault readFaultEntry(TableReader& table, faults::FaultKind kind, const TeamIndex& team,
                         const engine::SimulationDef& sim);

/// "robot_loss", ... as the scenario file spells the kind.
inline std::string kindName(faults::FaultKind kind) { return std::string(faults::faultKindName(kind)); }

/// The kinds that act on links and take `graph`.
inline bool isLinkFault(faults::FaultKind kind) {
  return kind == faults::FaultKind::kLinkDropout || kind == faults::FaultKind::kCommDelay;
}

}  // namespace formsim::scenarios
