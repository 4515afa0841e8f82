#pragma once
// What the figure reads from a run directory: timeseries.csv (one row per robot per
// recorded sample, columns found by name, extra columns ignored) and summary.json (the
// scenario name and, when present, the fault windows).

#include <filesystem>
#include <string>
#include <vector>

namespace formsim::render {

struct RobotSeries {
  std::string id;                          ///< the "robot" column as written
  std::string role;                        ///< "leader", "intelligent", "simple", ... (first row's)
  std::vector<double> t;                   ///< s
  std::vector<double> handX, handY;        ///< m, true hand point
  std::vector<double> x, y, heading;       ///< m, m, rad: axle centre pose
  std::vector<double> estimationErrorM;    ///< m
  std::vector<double> estimationErrorRad;  ///< rad, signed
  std::vector<char> alive;
};

struct FaultWindow {
  std::string label;    ///< kind or id
  double tStart = 0.0;  ///< s
  double tEnd = -1.0;   ///< s; negative: to the end of the run
};

struct RunData {
  std::string scenario;
  std::vector<RobotSeries> robots;            ///< in order of first appearance
  std::vector<double> teamT, formationError;  ///< one value per sample time (m)
  std::vector<FaultWindow> faults;
  double tStart = 0.0, tEnd = 0.0;  ///< s, the recorded span
  double duration = 0.0;            ///< s, summary.json's duration_s (0: unknown)
  bool hasEstimationM = false, hasEstimationRad = false, hasFormation = false;
};

/// Reads RUN_DIR/timeseries.csv and, if present, RUN_DIR/summary.json. `handOffset` (m)
/// places the hand point ahead of the axle when the CSV has no hand_x/hand_y columns.
bool loadRun(const std::filesystem::path& runDir, double handOffset, RunData& run,
             std::string& error);

}  // namespace formsim::render
