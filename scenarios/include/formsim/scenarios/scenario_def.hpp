#pragma once
// A scenario as loaded from TOML: the engine's compiled model plus what only the
// scenario knows (its name, outputs, and the id <-> index map of its robots).

#include <formsim/engine/simulation_def.hpp>
#include <formsim/faults/fault_def.hpp>
#include <formsim/scenarios/expectation.hpp>

#include <string>
#include <vector>

namespace formsim::scenarios {

struct OutputDef {
  int recordEvery = 1;      ///< controller samples between rows of timeseries.csv
  bool timeseries = true;   ///< write timeseries.csv at all
  int trailLength = 600;    ///< samples of hand-point history kept for drawing
};

/// [render]: how frames and videos of the scenario look (formsim run --frames/--video).
struct RenderDef {
  int width = 1280;                  ///< px
  int height = 720;                  ///< px
  double fps = 30.0;                 ///< frames per simulated second
  bool followCamera = true;          ///< follow the team; false: the fixed view below
  engine::Vec2 centre{0.0, 0.0};     ///< m, fixed view centre
  double viewWidth = 4.0;            ///< m, fixed view width
  double margin = 0.5;               ///< m, kept around the team by the follow camera
  bool trails = true, edges = true, estimatedFrames = true, hud = true, chart = true, legend = true;
  double trailSeconds = 10.0;        ///< s of hand-point trail
};

struct ScenarioDef {
  std::string name;         ///< [scenario] name, or the file's stem
  std::string description;
  std::string sourcePath;   ///< the file it came from
  engine::SimulationDef sim;
  OutputDef output;
  std::vector<faults::FaultDef> faults;  ///< [[faults]], in file order
  faults::RecoveryDef recovery;          ///< [recovery]: how fault recovery is judged
  std::vector<ExpectationDef> expectations;  ///< [[expect]], in file order
  RenderDef render;                      ///< [render]
  std::vector<std::string> overrides;  ///< the --set k=v applied, in order

  /// Index of the robot with this scenario id, or -1.
  int robotIndex(int id) const;
};

}  // namespace formsim::scenarios
