#include "sweep_report.hpp"

#include <formsim/scenarios/output_files.hpp>
#include "robustness_map.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

namespace formsim::app {

namespace {

namespace fs = std::filesystem;

std::string shortNumber(const std::optional<double>& v) {
  if (!v) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", *v);
  return text;
}

std::string padded(const std::string& text, std::size_t width, bool right = false) {
  if (text.size() >= width) return text;
  const std::string pad(width - text.size(), ' ');
  return right ? pad + text : text + pad;
}

// The closing summary's table: a row per cell, its runs and passes, and per expectation
// the mean and sd of the value, the worst value and the worst margin.
void printCellTable(const scenarios::RobustnessCells& cells) {
  const bool hasX = !cells.xName.empty(), hasY = !cells.yName.empty();
  std::cout << "  per cell" << (hasX ? " of " + cells.xName + (hasY ? " x " + cells.yName : std::string()) : "")
            << ", all seeds together; per expectation [N], its value's mean and standard deviation, and the value\n"
            << "  and margin of the worst run (the smallest margin):\n";
  for (std::size_t e = 0; e < cells.expectations.size(); ++e) {
    const scenarios::SweepExpectation& ex = cells.expectations[e];
    std::cout << "    [" << e + 1 << "] " << ex.name << (ex.unit.empty() ? "" : " (" + ex.unit + ")") << "\n";
  }
  std::size_t xw = cells.xName.size(), yw = cells.yName.size();
  for (const std::string& l : cells.xLabels) xw = std::max(xw, l.size());
  for (const std::string& l : cells.yLabels) yw = std::max(yw, l.size());
  std::string head = "    " + (hasX ? padded(cells.xName, xw) + "  " : "") + (hasY ? padded(cells.yName, yw) + "  " : "") +
                     "runs  pass";
  for (std::size_t e = 0; e < cells.expectations.size(); ++e)
    head += padded("[" + std::to_string(e + 1) + "] mean", 12, true) + padded("sd", 11, true) +
            padded("worst", 11, true) + padded("margin", 11, true);
  std::cout << head << "\n";
  for (std::size_t y = 0; y < cells.yLabels.size(); ++y) {
    for (std::size_t x = 0; x < cells.xLabels.size(); ++x) {
      const scenarios::CellStats& c = cells.cells[y][x];
      std::string line = "    " + (hasX ? padded(cells.xLabels[x], xw) + "  " : "") +
                         (hasY ? padded(cells.yLabels[y], yw) + "  " : "") + padded(std::to_string(c.runs), 4, true) +
                         "  " + padded(std::to_string(c.passed), 4, true);
      for (const scenarios::ExpectationStats& s : c.expectations)
        line += padded(shortNumber(s.mean), 12, true) + padded(shortNumber(s.sd), 11, true) +
                padded(shortNumber(s.worstValue), 11, true) + padded(shortNumber(s.worstMargin), 11, true);
      std::cout << line << "\n";
    }
  }
}

void drawMaps(const fs::path& dir, const scenarios::RobustnessCells& cells, const std::string& name,
              std::size_t runs, bool hasMapAxes, bool quiet) {
  if (!hasMapAxes) {
    if (!quiet) std::cout << "  maps skipped: the sweep has no axis to draw\n";
    return;
  }
  const std::string count = " (" + std::to_string(runs) + " runs)";
  std::string error;
  const fs::path passMap = dir / "robustness_map.png", marginMap = dir / "worst_margin_map.png";
  if (writeRobustnessMap(cells, name + ": robustness map" + count, passMap.string(), error)) {
    if (!quiet) std::cout << "  map: " << passMap.string() << "\n";
  } else {
    std::cout << "  map skipped: " << error << "\n";
  }
  if (writeMarginMap(cells, name + ": worst margins" + count, marginMap.string(), error)) {
    if (!quiet) std::cout << "  worst-margin map: " << marginMap.string() << "\n";
  } else {
    std::cout << "  worst-margin map skipped: " << error << "\n";
  }
}

}  // namespace

SweepTotals sweepTotals(const scenarios::ResultTable& results) {
  SweepTotals t;
  const int completed = results.column("completed"), passed = results.column("passed");
  for (const std::vector<std::string>& row : results.rows) {
    ++t.runs;
    if (completed >= 0 && row[static_cast<std::size_t>(completed)] != "1") {
      ++t.failed;
    } else if (passed >= 0 && row[static_cast<std::size_t>(passed)] == "1") {
      ++t.passed;
    } else {
      ++t.missed;
    }
  }
  return t;
}

std::string totalsText(const SweepTotals& t) {
  return std::to_string(t.passed) + " passed, " + std::to_string(t.missed) + " missed an expectation, " +
         std::to_string(t.failed) + " failed to run";
}

bool writeSweepReport(const fs::path& dir, const scenarios::SweepManifest& manifest,
                      const scenarios::ResultTable& results, bool quiet, std::string& error) {
  const scenarios::RobustnessCells cells = scenarios::robustnessCells(manifest, results);
  const fs::path csv = dir / "cells.csv";
  if (!scenarios::writeFileAtomically(csv.string(), scenarios::cellsCsv(cells), error)) return false;
  if (!quiet) {
    printCellTable(cells);
    std::cout << "  cells: " << csv.string() << "\n";
  }
  drawMaps(dir, cells, manifest.name, results.rows.size(), !manifest.mapAxes.empty(), quiet);
  return true;
}

}  // namespace formsim::app
