#pragma once
// Made-up snapshots with every element a frame can show (roles, faulty links, a lost
// robot, a new leader, trails, history), for the renderer's tests, benchmarks and the
// example images in docs/. Geometry follows the paper's box formation on a circle,
// but nothing here is simulated: errors are smooth invented curves.

#include <formsim/engine/snapshot.hpp>

#include <filesystem>
#include <string>

namespace formsim::render {

struct SyntheticSceneOptions {
  int robots = 4;          ///< 4: the paper's box; more: a square grid formation
  double t = 12.0;         ///< s, the instant shown
  double duration = 60.0;  ///< s, length of the made-up run
  bool faults = true;      ///< link loss, delay, link down, robot failure, new leader
  double trailSeconds = 8.0;
  std::string name = "box_formation_link_faults";
};

engine::WorldSnapshot syntheticSnapshot(const SyntheticSceneOptions& options = {});

/// Writes a made-up run directory (timeseries.csv at `samplePeriod`, summary.json with
/// the fault windows) from the synthetic scene, for the figure's tests and examples.
bool writeSyntheticRun(const std::filesystem::path& dir, const SyntheticSceneOptions& options,
                       double samplePeriod, std::string& error);

}  // namespace formsim::render
