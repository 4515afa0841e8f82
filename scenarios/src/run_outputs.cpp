#include <formsim/scenarios/run_outputs.hpp>

#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace formsim::scenarios {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTimeseries = "timeseries.csv";
constexpr const char* kEvents = "events.jsonl";
constexpr const char* kSummary = "summary.json";

std::string finalName(const std::string& directory, const char* name) {
  return (fs::path(directory) / name).string();
}

// Shortest text that reads back to the same double: byte-identical across runs.
void appendNumber(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void appendInt(std::string& out, long long value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}


void appendIdList(std::string& out, const std::vector<int>& ids) {
  out += '[';
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i) out += ',';
    appendInt(out, ids[i]);
  }
  out += ']';
}

}  // namespace

void ResultDigest::add(const std::string& bytes) {
  for (unsigned char c : bytes) {
    hash_ ^= c;
    hash_ *= 0x100000001b3ULL;
  }
}

std::string ResultDigest::hex() const {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash_));
  return buffer;
}

namespace {

// The value of each column; roles are written by name, and as their enum here.
using Sample = engine::SampleRecord;
using Robot = engine::RobotRecord;
using Column = TimeseriesColumn;
constexpr Column::Type kNumber = Column::Type::kNumber;
constexpr Column::Type kInteger = Column::Type::kInteger;
constexpr TimeseriesColumn kColumns[] = {
    {"t", kNumber, [](const Sample& s, const Robot&) { return s.t; }},
    {"robot", kInteger, [](const Sample&, const Robot& r) { return static_cast<double>(r.id); }},
    {"role", Column::Type::kRole, [](const Sample&, const Robot& r) { return static_cast<double>(r.role); }},
    {"x", kNumber, [](const Sample&, const Robot& r) { return r.handPoint.x(); }},
    {"y", kNumber, [](const Sample&, const Robot& r) { return r.handPoint.y(); }},
    {"heading", kNumber, [](const Sample&, const Robot& r) { return r.pose.z(); }},
    {"odom_x", kNumber, [](const Sample&, const Robot& r) { return r.odometryHandPoint.x(); }},
    {"odom_y", kNumber, [](const Sample&, const Robot& r) { return r.odometryHandPoint.y(); }},
    {"odom_heading", kNumber, [](const Sample&, const Robot& r) { return r.odometryPose.z(); }},
    {"est_x", kNumber, [](const Sample&, const Robot& r) { return r.estimate.x(); }},
    {"est_y", kNumber, [](const Sample&, const Robot& r) { return r.estimate.y(); }},
    {"est_theta", kNumber, [](const Sample&, const Robot& r) { return r.estimate.z(); }},
    {"desired_x", kNumber, [](const Sample&, const Robot& r) { return r.trueDesiredPoint.x(); }},
    {"desired_y", kNumber, [](const Sample&, const Robot& r) { return r.trueDesiredPoint.y(); }},
    {"estimation_error_m", kNumber, [](const Sample&, const Robot& r) { return r.estimationError; }},
    {"estimation_error_rad", kNumber, [](const Sample&, const Robot& r) { return r.estimationErrorRad; }},
    {"tracking_error_m", kNumber, [](const Sample&, const Robot& r) { return r.trackingError; }},
    {"formation_error_m", kNumber, [](const Sample& s, const Robot&) { return s.team.formationError; }},
    {"wheel_left", kNumber, [](const Sample&, const Robot& r) { return r.wheelSpeed[0]; }},
    {"wheel_right", kNumber, [](const Sample&, const Robot& r) { return r.wheelSpeed[1]; }},
    {"slip_left", kNumber, [](const Sample&, const Robot& r) { return r.wheelSlip[0]; }},
    {"slip_right", kNumber, [](const Sample&, const Robot& r) { return r.wheelSlip[1]; }},
    {"alive", kInteger, [](const Sample&, const Robot& r) { return r.alive ? 1.0 : 0.0; }},
    {"is_leader", kInteger,
     [](const Sample&, const Robot& r) { return r.role == engine::Role::kLeader ? 1.0 : 0.0; }},
    {"isolated", kInteger, [](const Sample&, const Robot& r) { return r.isolated ? 1.0 : 0.0; }},
    {"axle_x", kNumber, [](const Sample&, const Robot& r) { return r.pose.x(); }},
    {"axle_y", kNumber, [](const Sample&, const Robot& r) { return r.pose.y(); }},
    // Last, and only while [control.safety] is on, so that the files of a run without it
    // (and their digests) stay as they were.
    {"safety_correction", kNumber, [](const Sample&, const Robot& r) { return r.safetyCorrection; }},
};

}  // namespace

std::span<const TimeseriesColumn> timeseriesColumns(bool safetyLayer) {
  const std::span<const TimeseriesColumn> all(kColumns);
  return safetyLayer ? all : all.first(all.size() - 1);
}

std::string timeseriesHeader(bool safetyLayer, std::span<const std::string> schemeColumns) {
  std::string out;
  for (const TimeseriesColumn& c : timeseriesColumns(safetyLayer)) {
    if (!out.empty()) out += ',';
    out += c.name;
  }
  for (const std::string& name : schemeColumns) out += "," + name;
  return out + "\n";
}

void appendTimeseriesRows(const engine::SampleRecord& record, std::string& out) {
  const std::size_t own = record.schemeColumns.size();
  for (std::size_t index = 0; index < record.robots.size(); ++index) {
    const engine::RobotRecord& r = record.robots[index];
    bool first = true;
    for (const TimeseriesColumn& c : timeseriesColumns(record.safetyLayer)) {
      if (!first) out += ',';
      first = false;
      switch (c.type) {
        case Column::Type::kNumber:
          appendNumber(out, c.value(record, r));
          break;
        case Column::Type::kInteger:
          appendInt(out, static_cast<long long>(c.value(record, r)));
          break;
        case Column::Type::kRole:
          out += engine::roleName(r.role);
          break;
      }
    }
    for (std::size_t c = 0; c < own; ++c) {
      out += ',';
      appendNumber(out, record.schemeValues[index * own + c]);
    }
    out += '\n';
  }
}

std::string eventLine(const engine::SimEvent& event) {
  std::string out = "{\"t\":";
  appendNumber(out, event.t);
  out += ",\"sample\":";
  appendInt(out, event.sample);
  switch (event.kind) {
    case engine::EventKind::kTopology:
      out += ",\"type\":\"topology\",\"spanning_tree\":";
      out += event.spanningTree ? "true" : "false";
      out += ",\"cut_off\":";
      appendIdList(out, event.robotIds);
      out += ",\"leaders\":";
      appendIdList(out, event.leaderIds);
      out += ",\"estimation_edges\":";
      appendInt(out, event.estimationEdges);
      out += ",\"control_edges\":";
      appendInt(out, event.controlEdges);
      if (event.estimatorSpectralRadius >= 0) {
        out += ",\"estimator_spectral_radius\":";
        appendNumber(out, event.estimatorSpectralRadius);
      }
      break;
    case engine::EventKind::kIsolated:
      out += ",\"type\":\"isolated\",\"robots\":";
      appendIdList(out, event.robotIds);
      break;
    case engine::EventKind::kReconnected:
      out += ",\"type\":\"reconnected\",\"robots\":";
      appendIdList(out, event.robotIds);
      break;
    case engine::EventKind::kNonFinite:
      out += ",\"type\":\"non_finite\",\"robot\":";
      if (event.robotIds.empty()) {
        out += "null";
      } else {
        appendInt(out, event.robotIds.front());
      }
      out += ",\"quantity\":" + jsonString(event.quantity);
      break;
    case engine::EventKind::kContact:
      out += ",\"type\":\"contact\",\"robots\":";
      appendIdList(out, event.robotIds);
      out += ",\"with\":\"";
      out += engine::contactWithName(event.contactWith);
      out += '"';
      if (event.contactIndex >= 0) {
        out += ",\"index\":";
        appendInt(out, event.contactIndex);
      }
      out += ",\"impulse\":";
      appendNumber(out, event.normalImpulse);
      break;
  }
  out += "}\n";
  return out;
}

std::string shortestNumber(double value) {
  std::string out;
  appendNumber(out, value);
  return out;
}

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string warningEventLine(const std::string& message) {
  return "{\"t\":0,\"sample\":0,\"type\":\"warning\",\"message\":" + jsonString(message) + "}\n";
}

std::string faultEventLine(const faults::FaultEvent& event, const std::vector<std::string>& targets) {
  const faults::ScheduledFault& f = *event.fault;
  std::string line = "{\"t\":" + shortestNumber(event.t) + ",\"sample\":" + std::to_string(event.sample) +
                     ",\"type\":\"" + (event.start ? "fault_start" : "fault_end") + "\",\"id\":" + jsonString(f.def.id) +
                     ",\"kind\":\"" + std::string(faults::faultKindName(f.def.kind())) + "\",\"targets\":[";
  for (std::size_t i = 0; i < targets.size(); ++i) line += (i ? "," : "") + jsonString(targets[i]);
  return line + "]}\n";
}

RunOutputs::RunOutputs(std::string directory, bool writeTimeseries, bool safetyColumn,
                       std::vector<std::string> schemeColumns)
    : directory_(std::move(directory)),
      writeTimeseries_(writeTimeseries),
      safetyColumn_(safetyColumn),
      schemeColumns_(std::move(schemeColumns)) {}

RunOutputs::~RunOutputs() {
  if (!committed_) discard();
}

bool RunOutputs::open(std::string& error) {
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec) {
    error = "cannot create output directory " + directory_ + ": " + ec.message();
    return false;
  }
  if (writeTimeseries_ && !timeseries_.open(finalName(directory_, kTimeseries), error)) return false;
  if (!events_.open(finalName(directory_, kEvents), error)) return false;
  writeRows(timeseriesHeader(safetyColumn_, schemeColumns_));
  return true;
}

void RunOutputs::writeRows(const std::string& rows) {
  if (timeseries_.isOpen()) timeseries_.write(rows);
}

void RunOutputs::writeEventLine(const std::string& line) {
  if (events_.isOpen()) events_.write(line);
}

bool RunOutputs::failed() const { return timeseries_.failed() || events_.failed(); }

std::string RunOutputs::error() const {
  return timeseries_.failed() ? timeseries_.error() : events_.error();
}

bool RunOutputs::commit(const std::string& summaryJson, std::string& error) {
  // An old summary.json goes first, so that no moment shows it beside new files; the
  // bulky files next and summary.json last: a summary means a complete run.
  std::error_code ec;
  fs::remove(finalName(directory_, kSummary), ec);
  if (!writeTimeseries_) fs::remove(finalName(directory_, kTimeseries), ec);
  if (timeseries_.isOpen() && !timeseries_.commit(error)) return false;
  if (!events_.commit(error)) return false;
  PartialFile summary;
  if (!summary.open(finalName(directory_, kSummary), error)) return false;
  summary.write(summaryJson);
  if (!summary.commit(error)) return false;
  committed_ = true;
  return true;
}

bool RunOutputs::commitIncomplete(std::string& error) {
  std::error_code ec;
  fs::remove(finalName(directory_, kSummary), ec);
  if (timeseries_.isOpen() && !timeseries_.commit(error)) return false;
  if (!events_.commit(error)) return false;
  committed_ = true;
  return true;
}

void RunOutputs::discard() {
  timeseries_.discard();
  events_.discard();
}

}  // namespace formsim::scenarios
