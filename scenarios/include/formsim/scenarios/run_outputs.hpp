#pragma once
// The three files of a run: summary.json, timeseries.csv and events.jsonl (the output
// contract is in docs/outputs.md). Each is written under a temporary name (output_files.hpp)
// and renamed only when the run completes, so a failed or interrupted run leaves nothing
// that looks complete.

#include <formsim/engine/records.hpp>
#include <formsim/faults/scheduler.hpp>
#include <formsim/scenarios/output_files.hpp>
#include <formsim/scenarios/scenario_def.hpp>

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace formsim::scenarios {

/// A running 64-bit FNV-1a digest of the recorded results, so that a user can compare two
/// runs with one string.
class ResultDigest {
 public:
  void add(const std::string& bytes);
  std::string hex() const;

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

/// One column of timeseries.csv: its name, how it is written, and how a robot's row gets
/// its value. The CSV writer and Session readers (Python's state()) both go through this
/// table, so a column means the same in both.
struct TimeseriesColumn {
  enum class Type {
    kNumber,   ///< shortest round-trip decimal
    kInteger,  ///< robot id, 0/1 flags
    kRole,     ///< "leader", "intelligent" or "simple"
  };
  const char* name;
  Type type;
  double (*value)(const engine::SampleRecord& sample, const engine::RobotRecord& robot);
};
/// Every column, in file order (docs/outputs.md); the last, safety_correction, only with
/// the safety layer on.
std::span<const TimeseriesColumn> timeseriesColumns(bool safetyLayer = false);

/// One row per robot per recorded sample, formatted with shortest round-trip numbers
/// (with safety_correction when record.safetyLayer).
void appendTimeseriesRows(const engine::SampleRecord& record, std::string& out);
/// The header line; a scheme's own columns (SampleRecord::schemeColumns) come last.
std::string timeseriesHeader(bool safetyLayer = false, std::span<const std::string> schemeColumns = {});

/// One JSON object per line, each ending in a newline.
std::string eventLine(const engine::SimEvent& event);
/// {"t":..,"sample":..,"type":"fault_start" or "fault_end","id":..,"kind":..,"targets":[..]}
std::string faultEventLine(const faults::FaultEvent& event, const std::vector<std::string>& targets);
/// {"t":0,"sample":0,"type":"warning","message":...}
std::string warningEventLine(const std::string& message);
/// Shortest text that reads back to the same double (deterministic, JSON-valid).
std::string shortestNumber(double value);
/// `text` as a JSON string literal, quotes included.
std::string jsonString(const std::string& text);

/// The files of a run in a directory. The rows and lines come formatted (Session makes
/// them, and digests them); this only writes and moves files.
class RunOutputs {
 public:
  /// `safetyColumn`: the header has the safety layer's column ([control.safety] is on).
  /// `schemeColumns`: a scheme's own columns, after the fixed ones (Scheme::columns()).
  RunOutputs(std::string directory, bool writeTimeseries, bool safetyColumn = false,
             std::vector<std::string> schemeColumns = {});
  ~RunOutputs();  ///< removes the temporary files unless commit() succeeded
  RunOutputs(const RunOutputs&) = delete;
  RunOutputs& operator=(const RunOutputs&) = delete;

  /// Creates the directory, opens the temporary files and writes the CSV header. False
  /// with `error` set on failure.
  bool open(std::string& error);
  void writeRows(const std::string& rows);
  void writeEventLine(const std::string& line);
  /// Whether a write failed (a full disk); error() says which file and why. The run
  /// should stop: nothing more is written.
  bool failed() const;
  std::string error() const;
  /// Writes summary.json and renames every file into place.
  bool commit(const std::string& summaryJson, std::string& error);
  /// For a run that stopped on a non-finite state: timeseries.csv and events.jsonl up to
  /// that sample go into place, and no summary.json (an old one is removed), so the log
  /// shows what broke and nothing looks complete.
  bool commitIncomplete(std::string& error);
  /// Removes the temporary files (a failed or interrupted run).
  void discard();
  const std::string& directory() const { return directory_; }

 private:
  std::string directory_;
  bool writeTimeseries_ = true;
  bool safetyColumn_ = false;
  std::vector<std::string> schemeColumns_;
  PartialFile timeseries_;
  PartialFile events_;
  bool committed_ = false;
};

}  // namespace formsim::scenarios
