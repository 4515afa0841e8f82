// results.csv and sweep.json: reading, writing, merging, and the robustness map's cells.
#include <formsim/engine/metrics.hpp>
#include <formsim/scenarios/sweep.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <map>
#include <set>

namespace formsim::scenarios {

int ResultTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

std::string csvLine(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    const std::string& f = fields[i];
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      out += f;
      continue;
    }
    out += '"';
    for (const char c : f) {
      if (c == '"') out += '"';
      out += c;
    }
    out += '"';
  }
  return out + "\n";
}

bool parseResultTable(const std::string& text, ResultTable& out, std::string& error, std::size_t* completeBytes) {
  out = ResultTable{};
  // Only text up to the last newline outside quotes is complete.
  std::size_t complete = 0;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '"') quoted = !quoted;
    if (text[i] == '\n' && !quoted) complete = i + 1;
  }
  if (completeBytes) *completeBytes = complete;
  std::vector<std::string> fields;
  std::string field;
  quoted = false;
  int line = 1;
  for (std::size_t i = 0; i < complete; ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < complete && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else if (c == '\n') {
      if (!field.empty() && field.back() == '\r') field.pop_back();
      fields.push_back(std::move(field));
      field.clear();
      if (out.header.empty()) {
        out.header = std::move(fields);
      } else if (fields.size() != out.header.size()) {
        error = "line " + std::to_string(line) + " has " + std::to_string(fields.size()) + " fields; the header has " +
                std::to_string(out.header.size());
        return false;
      } else {
        out.rows.push_back(std::move(fields));
      }
      fields.clear();
      ++line;
    } else {
      field += c;
    }
  }
  return true;
}

SweepManifest manifestOf(const SweepDef& sweep) {
  SweepManifest m;
  m.name = sweep.name;
  m.points = sweepPointCount(sweep);
  for (const SweepAxis& a : sweep.axes) {
    m.axisNames.push_back(a.name);
    m.axisLabels.push_back(a.labels);
  }
  m.mapAxes = sweep.mapAxes;
  return m;
}

std::string manifestJson(const SweepManifest& m) {
  nlohmann::ordered_json j;
  j["name"] = m.name;
  j["points"] = m.points;
  nlohmann::ordered_json axes = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < m.axisNames.size(); ++i) axes.push_back({{"name", m.axisNames[i]}, {"labels", m.axisLabels[i]}});
  j["axes"] = axes;
  j["map"] = m.mapAxes;
  return j.dump(2) + "\n";
}

bool parseManifest(const std::string& json, SweepManifest& out, std::string& error) {
  try {
    const nlohmann::json j = nlohmann::json::parse(json);
    SweepManifest m;
    m.name = j.at("name").get<std::string>();
    m.points = j.at("points").get<std::size_t>();
    for (const auto& axis : j.at("axes")) {
      m.axisNames.push_back(axis.at("name").get<std::string>());
      m.axisLabels.push_back(axis.at("labels").get<std::vector<std::string>>());
    }
    m.mapAxes = j.at("map").get<std::vector<std::size_t>>();
    for (std::size_t a : m.mapAxes)
      if (a >= m.axisNames.size()) throw std::runtime_error("map axis out of range");
    out = std::move(m);
    return true;
  } catch (const std::exception& e) {
    error = std::string("not a sweep.json: ") + e.what();
    return false;
  }
}

std::vector<std::string> resultHeader(const SweepDef& sweep, const std::vector<std::string>& expectationNames) {
  std::vector<std::string> h{"index", "point"};
  for (const SweepAxis& a : sweep.axes) h.push_back(a.name);
  for (const char* c : {"seed", "completed", "passed", "digest"}) h.emplace_back(c);
  for (engine::Metric m : engine::kAllMetrics)
    for (const char* s : {"mean", "max", "final", "settled_mean", "settled_max"})
      h.push_back(std::string(engine::metricName(m)) + "_" + s);
  for (const std::string& name : expectationNames) {
    h.push_back("expect." + name + ".passed");
    h.push_back("expect." + name + ".margin");
  }
  h.emplace_back("error");
  return h;
}

bool mergeResultTables(const std::vector<ResultTable>& tables, ResultTable& out, std::string& error) {
  out = ResultTable{};
  if (tables.empty()) {
    error = "nothing to merge";
    return false;
  }
  out.header = tables.front().header;
  const int indexColumn = out.column("index"), pointColumn = out.column("point");
  if (indexColumn < 0 || pointColumn < 0) {
    error = "not a sweep's results.csv: no `index` and `point` columns";
    return false;
  }
  std::vector<std::pair<std::size_t, const std::vector<std::string>*>> rows;
  std::set<std::string> seen;
  for (std::size_t t = 0; t < tables.size(); ++t) {
    if (tables[t].header != out.header) {
      error = "table " + std::to_string(t + 1) + " has other columns than table 1: they come from different sweeps";
      return false;
    }
    for (const std::vector<std::string>& row : tables[t].rows) {
      if (!seen.insert(row[static_cast<std::size_t>(pointColumn)]).second) continue;
      const std::string& text = row[static_cast<std::size_t>(indexColumn)];
      std::size_t index = 0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), index);
      if (r.ec != std::errc()) {
        error = "bad index \"" + text + "\" in table " + std::to_string(t + 1);
        return false;
      }
      rows.emplace_back(index, &row);
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [index, row] : rows) out.rows.push_back(*row);
  return true;
}

std::optional<RobustnessCells> robustnessCells(const SweepManifest& manifest, const ResultTable& results) {
  if (manifest.mapAxes.empty()) return std::nullopt;
  RobustnessCells cells;
  const std::size_t xa = manifest.mapAxes[0];
  cells.xName = manifest.axisNames[xa];
  cells.xLabels = manifest.axisLabels[xa];
  const bool twoAxes = manifest.mapAxes.size() > 1;
  if (twoAxes) {
    cells.yName = manifest.axisNames[manifest.mapAxes[1]];
    cells.yLabels = manifest.axisLabels[manifest.mapAxes[1]];
  } else {
    cells.yLabels = {""};
  }
  cells.cells.assign(cells.yLabels.size(), std::vector<std::pair<int, int>>(cells.xLabels.size(), {0, 0}));
  const int xc = results.column(cells.xName);
  const int yc = twoAxes ? results.column(cells.yName) : -1;
  const int pc = results.column("passed");
  if (xc < 0 || pc < 0 || (twoAxes && yc < 0)) return cells;
  auto indexOf = [](const std::vector<std::string>& labels, const std::string& label) {
    const auto it = std::find(labels.begin(), labels.end(), label);
    return it == labels.end() ? -1 : static_cast<int>(it - labels.begin());
  };
  for (const std::vector<std::string>& row : results.rows) {
    const int x = indexOf(cells.xLabels, row[static_cast<std::size_t>(xc)]);
    const int y = twoAxes ? indexOf(cells.yLabels, row[static_cast<std::size_t>(yc)]) : 0;
    if (x < 0 || y < 0) continue;
    auto& cell = cells.cells[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
    cell.first += row[static_cast<std::size_t>(pc)] == "1";
    cell.second += 1;
  }
  return cells;
}

}  // namespace formsim::scenarios
