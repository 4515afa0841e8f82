#include "run_budget.hpp"

#include <formsim/scenarios/diagnostics.hpp>
#include <formsim/scenarios/output_files.hpp>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <vector>

namespace formsim::app {

namespace {

// Measured on the shipped scenarios (docs: README, Reliability): a timeseries row is
// 396 (grid100) to 450 bytes (paper case 1, whose 4,801 rows are 2.16 MB), summary.json
// about 800 bytes a robot, a 1280x720 PNG frame of a run 0.25-0.45 bytes a pixel, an mp4
// frame about 0.01. The estimates take the high end, so that a refusal is never a close call.
constexpr double kBytesPerRow = 500.0;
constexpr double kSummaryBytesPerRobot = 1000.0;
constexpr double kPngBytesPerPixel = 0.5;
constexpr double kVideoBytesPerPixel = 0.02;

std::string originText(const scenarios::ScenarioDef& scenario, const std::string& key) {
  const std::string origin = scenario.originOf(key);
  return origin.empty() ? key + " (default)" : key + " from " + origin;
}

std::string megabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f MB", std::ceil(bytes / 1e6));
  return text;
}

// The device of the nearest existing folder of `path`: outputs on one file system share
// its free space.
dev_t deviceOf(std::filesystem::path path) {
  std::error_code ec;
  if (path.empty()) path = ".";
  while (!std::filesystem::exists(path, ec) && path.has_parent_path() && path != path.parent_path())
    path = path.parent_path();
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? st.st_dev : 0;
}

}  // namespace

std::int64_t plannedFrames(const scenarios::ScenarioDef& scenario, double fps) {
  // The frame clock's count (frame_clock.hpp): frame times k / fps before the end, with
  // its millionth-of-a-frame rounding margin.
  const double frames = std::ceil(scenario.sim.duration * fps - 1e-6);
  return frames < 9e18 ? static_cast<std::int64_t>(std::max(frames, 0.0)) : INT64_MAX;
}

std::string checkFrameCount(const scenarios::ScenarioDef& scenario, const RunPlan& plan) {
  if (plan.framesDir.empty() && plan.videoFile.empty()) return {};
  const std::int64_t frames = plannedFrames(scenario, plan.fps);
  const std::string why = " (" + originText(scenario, "simulation.duration") + " at " +
                          scenarios::printable(plan.fpsOrigin) + ")";
  if (frames < 1) return "the run gives no frame" + why + ": raise the fps or the duration";
  const std::int64_t limit = scenario.limits.maxFrames;
  if (frames <= limit) return {};
  return std::to_string(frames) + " frames" + why + " is above the limit of " + std::to_string(limit) +
         "; raise it with [limits] max_frames = N or --set limits.max_frames=N (at most 100000000)";
}

std::string checkDiskSpace(const scenarios::ScenarioDef& scenario, const RunPlan& plan) {
  struct Output {
    std::string path;
    double bytes;
  };
  std::vector<Output> outputs;
  const double pixels = static_cast<double>(plan.width) * plan.height;
  const double frames = plan.framesDir.empty() && plan.videoFile.empty() ? 0.0 : plannedFrames(scenario, plan.fps);
  if (scenario.output.timeseries) {
    const double rows = static_cast<double>(scenario.sim.robots.size()) *
                        (static_cast<double>(scenario.sim.totalSamples()) / scenario.output.recordEvery + 1.0);
    outputs.push_back({plan.outDir, rows * kBytesPerRow});
  }
  outputs.push_back({plan.outDir, static_cast<double>(scenario.sim.robots.size()) * kSummaryBytesPerRobot});
  if (!plan.framesDir.empty()) outputs.push_back({plan.framesDir, frames * pixels * kPngBytesPerPixel});
  if (!plan.videoFile.empty()) {
    outputs.push_back({std::filesystem::path(plan.videoFile).parent_path().string(), frames * pixels * kVideoBytesPerPixel});
  }
  std::map<dev_t, std::pair<double, std::string>> needs;  // bytes and a path on each device
  for (const Output& o : outputs) {
    auto& need = needs[deviceOf(o.path)];
    need.first += o.bytes;
    need.second = o.path.empty() ? "." : o.path;
  }
  for (const auto& [device, need] : needs) {
    const auto free = scenarios::freeBytes(need.second);
    if (!free || static_cast<double>(*free) >= need.first) continue;
    return "the outputs need about " + megabytes(need.first) + " and the file system of " +
           scenarios::printable(need.second) + " has " + megabytes(static_cast<double>(*free)) +
           " free; write elsewhere (--out, --frames, --video), record fewer rows (--set output.record_every=N), "
           "or run shorter (--duration)";
  }
  return {};
}

}  // namespace formsim::app
