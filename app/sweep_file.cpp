#include "sweep_file.hpp"
#include <formsim/scenarios/toml_parse.hpp>

#include <formsim/scenarios/input_file.hpp>
#include <formsim/scenarios/loader.hpp>
#include <formsim/scenarios/sweep.hpp>

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace formsim::app {

namespace {

constexpr std::size_t kFailingPointsShown = 5;

std::string describe(const scenarios::SweepDef& sweep) {
  std::string axes;
  for (const scenarios::SweepAxis& a : sweep.axes) axes += (axes.empty() ? "" : " x ") + a.name;
  const std::size_t runs = scenarios::sweepPointCount(sweep);
  return "sweep " + sweep.name + ": " + std::to_string(runs) + (runs == 1 ? " run" : " runs") + " of " +
         std::filesystem::path(sweep.scenarioPath).filename().string() + (axes.empty() ? "" : ", axes " + axes);
}

// Every combination of axis values, loaded with the first seed: the other seeds change
// only simulation.seed, which any point takes.
bool checkPoints(const scenarios::SweepDef& sweep) {
  const std::size_t stride = std::max<std::size_t>(1, sweep.seeds.size());
  std::size_t failing = 0;
  for (std::size_t i = 0; i < scenarios::sweepPointCount(sweep); i += stride) {
    const scenarios::SweepPoint point = scenarios::sweepPoint(sweep, i);
    const scenarios::LoadResult loaded = scenarios::loadScenarioFile(sweep.scenarioPath, point.overrides);
    if (loaded.ok()) continue;
    if (++failing > kFailingPointsShown) continue;
    for (const scenarios::Diagnostic& d : loaded.diagnostics)
      if (d.severity == scenarios::Severity::kError)
        std::cerr << sweep.sourcePath << ": point " << point.key << ": " << d.format() << "\n";
  }
  if (failing > kFailingPointsShown)
    std::cerr << sweep.sourcePath << ": ... and " << failing - kFailingPointsShown << " more points fail\n";
  return failing == 0;
}

}  // namespace

bool isSweepFile(const std::string& path) {
  if (path.ends_with(".sweep.toml")) return true;
  // Read as the loader reads it: a FIFO or /dev/zero is the loader's to refuse, not to block here.
  std::string text, error;
  if (!scenarios::readInputFile(path, text, error)) return false;
  try {
    const toml::table root = scenarios::parseToml(text, path);
    return root.contains("sweep") && root.get("sweep")->is_table();
  } catch (const toml::parse_error&) {
    return false;  // the scenario loader reports the syntax error
  }
}

bool checkSweepFile(const std::string& path, std::string& summary) {
  const scenarios::SweepLoadResult loaded = scenarios::loadSweepFile(path);
  for (const scenarios::Diagnostic& d : loaded.diagnostics) std::cerr << d.format() << "\n";
  if (!loaded.ok()) return false;
  if (!checkPoints(*loaded.sweep)) return false;
  summary = describe(*loaded.sweep);
  return true;
}

std::string sweepCommandFor(const std::string& path) { return "formsim sweep " + path + " --out DIR"; }

}  // namespace formsim::app
