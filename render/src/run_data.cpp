#include "run_data.hpp"

#include <cmath>
#include <map>

namespace formsim::render {

namespace {

// A robot id as the CSV writes it: an integer. A damaged file's value out of the range
// of integers a double holds exactly (or not a number) shows as "?".
std::string idText(double v) {
  constexpr double kExactIntegers = 9007199254740992.0;  // 2^53
  return std::abs(v) < kExactIntegers ? std::to_string(static_cast<long long>(v)) : "?";
}

std::string roleText(double v) {
  if (!std::isfinite(v) || v < 0 || v > 2) return "";
  return engine::roleName(static_cast<engine::Role>(static_cast<int>(v)));
}

}  // namespace

bool runDataFrom(const scenarios::RunRecord& rec, double handOffset, RunData& run, std::string& error) {
  run = RunData{};
  const int cT = rec.column("t"), cRobot = rec.column("robot"), cX = rec.column("x"), cY = rec.column("y");
  std::string missing;
  for (auto [name, c] : {std::pair{"t", cT}, std::pair{"robot", cRobot}, std::pair{"x", cX}, std::pair{"y", cY}})
    if (c < 0) missing += (missing.empty() ? "" : ", ") + std::string(name);
  if (!missing.empty()) {
    error = "timeseries.csv lacks the column(s) " + missing;
    return false;
  }
  if (rec.rows() == 0) {
    error = "timeseries.csv has a header but no rows";
    return false;
  }
  const auto column = [&](int c) -> const std::vector<double>* { return c >= 0 ? &rec.values[c] : nullptr; };
  const auto at = [](const std::vector<double>* col, std::size_t row, double fallback) {
    return col ? (*col)[row] : fallback;
  };
  // x, y are the true hand point; axle_x, axle_y the chassis' axle centre.
  const auto *heading = column(rec.column("heading")), *axleX = column(rec.column("axle_x")),
             *axleY = column(rec.column("axle_y")), *estM = column(rec.column("estimation_error_m")),
             *estRad = column(rec.column("estimation_error_rad")), *form = column(rec.column("formation_error_m")),
             *alive = column(rec.column("alive")), *role = column(rec.column("role"));
  run.hasEstimationM = estM != nullptr;
  run.hasEstimationRad = estRad != nullptr;
  run.hasFormation = form != nullptr;
  std::map<std::string, std::size_t, std::less<>> robotIndex;
  for (std::size_t k = 0; k < rec.rows(); ++k) {
    const double t = rec.values[cT][k];
    if (!std::isfinite(t)) {
      error = "timeseries.csv:" + std::to_string(k + 2) + ": the t column is not a number";
      return false;
    }
    const std::string id = idText(rec.values[cRobot][k]);
    auto it = robotIndex.find(id);
    if (it == robotIndex.end()) {
      it = robotIndex.emplace(id, run.robots.size()).first;
      run.robots.emplace_back();
      run.robots.back().id = id;
      run.robots.back().role = roleText(at(role, k, NAN));
    }
    RobotSeries& r = run.robots[it->second];
    const double handX = rec.values[cX][k], handY = rec.values[cY][k], h = at(heading, k, 0.0);
    r.t.push_back(t);
    r.handX.push_back(handX);
    r.handY.push_back(handY);
    r.heading.push_back(h);
    r.x.push_back(axleX && axleY ? (*axleX)[k] : handX - handOffset * std::cos(h));
    r.y.push_back(axleX && axleY ? (*axleY)[k] : handY - handOffset * std::sin(h));
    r.estimationErrorM.push_back(at(estM, k, NAN));
    r.estimationErrorRad.push_back(at(estRad, k, NAN));
    r.alive.push_back(!alive || (*alive)[k] != 0.0);
    // The team's formation error repeats on every robot's row: keep one per time.
    if (form && (run.teamT.empty() || t > run.teamT.back())) {
      run.teamT.push_back(t);
      run.formationError.push_back((*form)[k]);
    }
    run.tStart = k == 0 ? t : std::min(run.tStart, t);
    run.tEnd = std::max(run.tEnd, t);
  }
  run.scenario = rec.scenario;
  run.duration = rec.duration;
  for (const scenarios::RecordedFault& f : rec.faults)
    run.faults.push_back({f.kind.empty() ? (f.id.empty() ? "fault" : f.id) : f.kind, f.tStart, f.tEnd});
  return true;
}

bool loadRun(const std::filesystem::path& runDir, double handOffset, RunData& run, std::string& error,
             scenarios::RunRecord* record) {
  scenarios::RunRecord read;
  scenarios::RunRecord& rec = record ? *record : read;
  if (!scenarios::readRun(runDir, rec, error)) return false;
  if (!runDataFrom(rec, handOffset, run, error)) {
    error = (runDir / "").string() + error;  // "DIR/timeseries.csv: ..."
    return false;
  }
  return true;
}

}  // namespace formsim::render
