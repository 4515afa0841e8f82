#pragma once
// Parameter sweeps (docs/sweeps.md): a base scenario, axes over any scenario key (as
// `--set` paths, fault parameters by fault id), and seeds; every point of their cartesian
// product is one run, appended as a row of DIR/results.csv as soon as it finishes, so an
// interrupted sweep resumes where it stopped and shards on many machines merge into one.

#include <formsim/scenarios/diagnostics.hpp>
#include <formsim/scenarios/runner.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace formsim::scenarios {

struct SweepAxis {
  std::string name;                 ///< its column in results.csv and its map label
  std::string key;                  ///< the `--set` path, fault ids resolved to indices
  std::vector<std::string> values;  ///< each value as TOML text, as given to `--set`
  std::vector<std::string> labels;  ///< each value as written in results.csv and point keys
  int sourceLine = 0;
};

struct SweepDef {
  std::string name;          ///< [sweep] name, or the file's stem
  std::string sourcePath;    ///< the sweep file
  std::string scenarioPath;  ///< the base scenario, resolved against the sweep file's folder
  std::vector<std::string> fixedOverrides;  ///< [sweep] set: applied to every point first
  std::vector<SweepAxis> axes;              ///< in file order; the first varies slowest
  std::vector<std::uint64_t> seeds;         ///< empty: the scenario's own seed only
  std::vector<std::size_t> mapAxes;         ///< the robustness map's axes (x, then y); 0 to 2
};

struct SweepLoadResult {
  std::optional<SweepDef> sweep;
  std::vector<Diagnostic> diagnostics;
  bool ok() const { return sweep.has_value(); }
};

/// Reads a sweep file: its keys (unknown ones with a "did you mean"), its axes, and the
/// base scenario's fault ids for `faults.ID.key` paths. The points themselves are checked
/// by loading them (runSweep).
SweepLoadResult loadSweepFile(const std::string& path);

/// One run of a sweep.
struct SweepPoint {
  std::size_t index = 0;                 ///< in the whole sweep, 0-based
  std::vector<std::size_t> valueIndex;   ///< per axis
  std::optional<std::uint64_t> seed;
  std::string key;                       ///< "loss=0.2;delay=0.1;seed=3": stable across runs
  std::vector<std::string> overrides;    ///< fixed ones, then one per axis, then the seed
};

std::size_t sweepPointCount(const SweepDef& sweep);
SweepPoint sweepPoint(const SweepDef& sweep, std::size_t index);
/// Shard `k` of `n` (1-based) holds the points with index % n == k - 1.
bool inShard(std::size_t index, int k, int n);

/// results.csv as read back: a header and rows of fields.
struct ResultTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// The column's index, or -1.
  int column(const std::string& name) const;
};

/// Parses results.csv text (RFC 4180 quoting). A last line without its newline is an
/// interrupted append: it is dropped, and `completeBytes` says where it began.
bool parseResultTable(const std::string& text, ResultTable& out, std::string& error,
                      std::size_t* completeBytes = nullptr);
/// One CSV line, fields quoted where needed, with its newline.
std::string csvLine(const std::vector<std::string>& fields);

/// What a results folder needs beyond results.csv to be merged and drawn: DIR/sweep.json.
struct SweepManifest {
  std::string name;
  std::size_t points = 0;
  std::vector<std::string> axisNames;
  std::vector<std::vector<std::string>> axisLabels;
  std::vector<std::size_t> mapAxes;
};
SweepManifest manifestOf(const SweepDef& sweep);
std::string manifestJson(const SweepManifest& manifest);
bool parseManifest(const std::string& json, SweepManifest& out, std::string& error);

/// results.csv's columns: index, point, one per axis, seed, completed, passed, digest, the
/// team metrics' summaries, then `expect.NAME.passed` and `expect.NAME.margin` per
/// expectation of the base scenario, and error.
std::vector<std::string> resultHeader(const SweepDef& sweep, const std::vector<std::string>& expectationNames);

struct SweepRunOptions {
  std::string outDir;
  int jobs = 1;
  int shard = 1, shards = 1;          ///< run shard `shard` of `shards` (1-based)
  const std::atomic<bool>* stop = nullptr;
  /// Called after every finished run, from the thread that ran it, under a lock.
  std::function<void(const SweepPoint&, const RunReport&, std::size_t done, std::size_t todo)> onRun;
};

struct SweepRunReport {
  bool ok = false;                      ///< false: bad input or I/O error (`error`, `diagnostics`)
  std::string error;
  std::vector<Diagnostic> diagnostics;  ///< a point the scenario loader refused
  std::size_t inShard = 0;              ///< points in this shard
  std::size_t skipped = 0;              ///< already in results.csv (resumed)
  std::size_t ran = 0;                  ///< runs finished now
  std::size_t failed = 0;               ///< of those, runs that failed or missed an expectation
  bool interrupted = false;
};

/// Runs the shard's points that DIR/results.csv does not hold yet, `jobs` at once, one
/// simulation per thread, appending and flushing one row per finished run; writes
/// DIR/sweep.json. Every point is loaded (and so checked) before the first run.
SweepRunReport runSweep(const SweepDef& sweep, const SweepRunOptions& options);

/// Joins results tables with the same header: one row per point key (the first seen),
/// ordered by point index.
bool mergeResultTables(const std::vector<ResultTable>& tables, ResultTable& out, std::string& error);

/// Pass rate per cell of the manifest's map axes: cells[y][x] = {passed, runs}.
struct RobustnessCells {
  std::vector<std::string> xLabels, yLabels;
  std::string xName, yName;
  std::vector<std::vector<std::pair<int, int>>> cells;
};
/// Empty (no map) when the manifest has no map axis.
std::optional<RobustnessCells> robustnessCells(const SweepManifest& manifest, const ResultTable& results);

}  // namespace formsim::scenarios
