#include "run_data.hpp"

#include "json_scan.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace formsim::render {
namespace {

std::vector<std::string_view> splitCsv(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) {
      break;
    }
    start = comma + 1;
  }
  for (auto& f : fields) {
    while (!f.empty() && (f.back() == '\r' || f.back() == ' ')) {
      f.remove_suffix(1);
    }
    while (!f.empty() && f.front() == ' ') {
      f.remove_prefix(1);
    }
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"') {
      f = f.substr(1, f.size() - 2);
    }
  }
  return fields;
}

double toNumber(std::string_view s) {
  if (s.empty()) {
    return std::nan("");
  }
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc() && end == s.data() + s.size()) {
    return v;
  }
  if (s == "true") {
    return 1.0;
  }
  if (s == "false") {
    return 0.0;
  }
  return std::nan("");
}

bool readFile(const std::filesystem::path& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

void readSummary(const std::filesystem::path& path, RunData& run) {
  std::string text, error;
  JsonValue root;
  // The summary is optional for the figure: a missing or broken one costs only the title
  // and the fault shading.
  if (!readFile(path, text) || !parseJson(text, root, error) ||
      root.type != JsonValue::Type::kObject) {
    return;
  }
  run.scenario = root.stringOr("scenario", run.scenario);
  run.duration = root.numberOr("duration_s", 0.0);
  if (const JsonValue* s = root.find("scenario");
      s != nullptr && s->type == JsonValue::Type::kObject) {
    run.scenario = s->stringOr("name", run.scenario);
  }
  const JsonValue* faults = root.find("faults");
  if (faults == nullptr || faults->type != JsonValue::Type::kArray) {
    return;
  }
  for (const JsonValue& f : faults->items) {
    if (f.type != JsonValue::Type::kObject) {
      continue;
    }
    FaultWindow w;
    w.tStart = f.numberOr("t_start", f.numberOr("start", std::nan("")));
    if (!std::isfinite(w.tStart)) {
      continue;
    }
    w.tEnd = f.numberOr("t_end", f.numberOr("end", -1.0));
    w.label = f.stringOr("kind", f.stringOr("id", "fault"));
    run.faults.push_back(w);
  }
}

}  // namespace

bool loadRun(const std::filesystem::path& runDir, double handOffset, RunData& run,
             std::string& error) {
  run = RunData{};
  const auto csvPath = runDir / "timeseries.csv";
  std::ifstream in(csvPath);
  if (!in) {
    error = "cannot open " + csvPath.string() + " (is " + runDir.string() + " a run directory?)";
    return false;
  }
  std::string line;
  if (!std::getline(in, line)) {
    error = csvPath.string() + " is empty";
    return false;
  }
  std::map<std::string, int, std::less<>> column;
  {
    const auto names = splitCsv(line);
    for (std::size_t i = 0; i < names.size(); ++i) {
      column.emplace(std::string(names[i]), static_cast<int>(i));
    }
  }
  const auto index = [&](std::string_view name) {
    const auto it = column.find(name);
    return it == column.end() ? -1 : it->second;
  };
  const int cT = index("t"), cRobot = index("robot"), cX = index("x"), cY = index("y");
  std::string missing;
  for (auto [name, c] :
       {std::pair{"t", cT}, std::pair{"robot", cRobot}, std::pair{"x", cX}, std::pair{"y", cY}}) {
    if (c < 0) {
      missing += (missing.empty() ? "" : ", ") + std::string(name);
    }
  }
  if (!missing.empty()) {
    error = csvPath.string() + " lacks the column(s) " + missing;
    return false;
  }
  // x, y are the true hand point; axle_x, axle_y the chassis' axle centre (older runs
  // without them: the axle is handOffset behind the hand point).
  const int cRole = index("role"), cHeading = index("heading"), cAxleX = index("axle_x"),
            cAxleY = index("axle_y");
  const int cEstM = index("estimation_error_m"), cEstRad = index("estimation_error_rad");
  const int cForm = index("formation_error_m"), cAlive = index("alive");
  run.hasEstimationM = cEstM >= 0;
  run.hasEstimationRad = cEstRad >= 0;
  run.hasFormation = cForm >= 0;

  std::map<std::string, std::size_t, std::less<>> robotIndex;
  const auto field = [](const std::vector<std::string_view>& f, int c) {
    return c >= 0 && static_cast<std::size_t>(c) < f.size() ? f[static_cast<std::size_t>(c)]
                                                            : std::string_view{};
  };
  int lineNumber = 1;
  bool first = true;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (line.empty() || line == "\r") {
      continue;
    }
    const auto f = splitCsv(line);
    const double t = toNumber(field(f, cT));
    if (!std::isfinite(t)) {
      error =
          csvPath.string() + ":" + std::to_string(lineNumber) + ": the t column is not a number";
      return false;
    }
    const std::string_view id = field(f, cRobot);
    auto it = robotIndex.find(id);
    if (it == robotIndex.end()) {
      it = robotIndex.emplace(std::string(id), run.robots.size()).first;
      run.robots.emplace_back();
      run.robots.back().id = std::string(id);
      run.robots.back().role = std::string(field(f, cRole));
    }
    RobotSeries& r = run.robots[it->second];
    const double handX = toNumber(field(f, cX)), handY = toNumber(field(f, cY));
    const double heading = cHeading >= 0 ? toNumber(field(f, cHeading)) : 0.0;
    r.t.push_back(t);
    r.handX.push_back(handX);
    r.handY.push_back(handY);
    r.heading.push_back(heading);
    if (cAxleX >= 0 && cAxleY >= 0) {
      r.x.push_back(toNumber(field(f, cAxleX)));
      r.y.push_back(toNumber(field(f, cAxleY)));
    } else {
      r.x.push_back(handX - handOffset * std::cos(heading));
      r.y.push_back(handY - handOffset * std::sin(heading));
    }
    r.estimationErrorM.push_back(cEstM >= 0 ? toNumber(field(f, cEstM)) : std::nan(""));
    r.estimationErrorRad.push_back(cEstRad >= 0 ? toNumber(field(f, cEstRad)) : std::nan(""));
    r.alive.push_back(cAlive < 0 || toNumber(field(f, cAlive)) != 0.0);
    // The team's formation error repeats on every robot's row: keep one per time.
    if (cForm >= 0 && (run.teamT.empty() || t > run.teamT.back())) {
      run.teamT.push_back(t);
      run.formationError.push_back(toNumber(field(f, cForm)));
    }
    if (first) {
      run.tStart = t;
    }
    run.tStart = std::min(run.tStart, t);
    run.tEnd = std::max(run.tEnd, t);
    first = false;
  }
  if (run.robots.empty()) {
    error = csvPath.string() + " has a header but no rows";
    return false;
  }
  // Until the summary says otherwise, the run is named after its folder.
  const auto folder = runDir.lexically_normal();
  run.scenario =
      (folder.has_filename() ? folder.filename() : folder.parent_path().filename()).string();
  readSummary(runDir / "summary.json", run);
  return true;
}

}  // namespace formsim::render
