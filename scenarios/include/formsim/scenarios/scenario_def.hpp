#pragma once
// A scenario as loaded from TOML: the engine's compiled model plus what only the
// scenario knows (its name, outputs, and the id <-> index map of its robots).

#include <formsim/engine/simulation_def.hpp>
#include <formsim/faults/fault_def.hpp>

#include <string>
#include <vector>

namespace formsim::scenarios {

struct OutputDef {
  int recordEvery = 1;      ///< controller samples between rows of timeseries.csv
  bool timeseries = true;   ///< write timeseries.csv at all
  int trailLength = 600;    ///< samples of hand-point history kept for drawing
};

struct ScenarioDef {
  std::string name;         ///< [scenario] name, or the file's stem
  std::string description;
  std::string sourcePath;   ///< the file it came from
  engine::SimulationDef sim;
  OutputDef output;
  std::vector<faults::FaultDef> faults;  ///< [[faults]], in file order
  faults::RecoveryDef recovery;          ///< [recovery]: how fault recovery is judged
  std::vector<std::string> overrides;  ///< the --set k=v applied, in order

  /// Index of the robot with this scenario id, or -1.
  int robotIndex(int id) const;
};

}  // namespace formsim::scenarios
