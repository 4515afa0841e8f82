// Sweep files: [sweep] and [[axes]] (docs/sweeps.md).
#include <formsim/engine/random.hpp>
#include <formsim/scenarios/toml_parse.hpp>
#include <formsim/scenarios/input_file.hpp>
#include <formsim/scenarios/run_outputs.hpp>
#include <formsim/scenarios/sweep.hpp>

#include "diagnostic_sink.hpp"
#include "suggestions.hpp"
#include "toml_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

namespace formsim::scenarios {

namespace {

namespace fs = std::filesystem;

// Every point is loaded (and held) before the first run: the default keeps that to a few
// hundred megabytes; [sweep] max_points raises it up to the hard cap.
constexpr std::int64_t kDefaultMaxPoints = 10'000;
constexpr double kMaxPointsCap = 1e7;
// Draws of `uniform` axes come from the project's generator, a stream of their own.
constexpr std::uint64_t kSweepDrawPurpose = 0x5357454550ULL;  // "SWEEP"

std::string basicString(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04X", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// A value as `--set` reads it back.
std::string tomlText(const toml::node& node) {
  if (node.is_integer()) return std::to_string(*node.value<std::int64_t>());
  if (node.is_floating_point()) return shortestNumber(*node.value<double>());
  if (node.is_boolean()) return *node.value<bool>() ? "true" : "false";
  if (node.is_string()) return basicString(*node.value<std::string>());
  if (const toml::array* array = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < array->size(); ++i) out += (i ? ", " : "") + tomlText(*array->get(i));
    return out + "]";
  }
  if (const toml::table* table = node.as_table()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [key, value] : *table) {
      out += std::string(first ? " " : ", ") + pathKey(key.str()) + " = " + tomlText(value);
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  // Dates and times, as toml++ writes them.
  std::ostringstream text;
  node.visit([&text](const auto& value) {
    if constexpr (toml::is_date<decltype(value)> || toml::is_time<decltype(value)> ||
                  toml::is_date_time<decltype(value)>)
      text << value;
  });
  return text.str();
}

// A value as results.csv and point keys show it: strings bare, numbers shortest.
std::string labelText(const toml::node& node) {
  if (node.is_string()) return *node.value<std::string>();
  return tomlText(node);
}

// 0.1 * 3 is 0.30000000000000004: generated values are rounded to 12 significant digits.
double tidy(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.12g", value);
  return std::strtod(text, nullptr);
}

double tidyDraw(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6g", value);
  return std::strtod(text, nullptr);
}

std::optional<std::size_t> parseIndex(std::string_view text) {
  std::size_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

// The ids of the base scenario's [[faults]], in order; empty when it cannot be read (the
// scenario loader will say why when the points are loaded).
std::vector<std::string> faultIds(const std::string& scenarioPath) {
  std::vector<std::string> ids;
  std::string text, error;
  if (!readInputFile(scenarioPath, text, error)) return ids;
  try {
    const toml::table root = parseToml(text, scenarioPath);
    if (const toml::array* list = root["faults"].as_array()) {
      for (const toml::node& entry : *list) {
        const toml::table* table = entry.as_table();
        const auto id = table ? (*table)["id"].value<std::string>() : std::nullopt;
        ids.push_back(id.value_or(""));
      }
    }
  } catch (const std::exception&) {
  }
  return ids;
}

class SweepReader {
 public:
  SweepReader(toml::table& root, const std::string& path, DiagnosticSink& sink)
      : root_(root), path_(path), sink_(sink) {}

  SweepDef read() {
    SweepDef def;
    def.sourcePath = path_;
    TableReader top(&root_, "", sink_);
    std::vector<std::string> mapNames;
    const toml::node* mapNode = nullptr;
    {
      TableReader sweep(top.table("sweep"), "sweep", sink_);
      if (!sweep.present()) sink_.error(sweep.where(), "sweep", "missing the [sweep] table (with `scenario`)");
      def.name = fs::path(path_).stem().string();
      if (def.name.size() > 6 && def.name.ends_with(".sweep")) def.name.resize(def.name.size() - 6);
      sweep.string("name", def.name);
      std::string scenario;
      if (sweep.present() && sweep.require("scenario") && sweep.string("scenario", scenario)) {
        const fs::path resolved = fs::path(scenario).is_absolute() ? fs::path(scenario)
                                                                   : fs::path(path_).parent_path() / scenario;
        def.scenarioPath = resolved.lexically_normal().string();
        if (!fs::exists(def.scenarioPath))
          sink_.error(sweep.get("scenario")->source(), "sweep.scenario",
                      "no such scenario file: " + def.scenarioPath + " (paths are relative to the sweep file)");
      }
      readSeeds(sweep, def);
      sweep.integer64("max_points", maxPoints_, {.atLeast = 1.0, .atMost = kMaxPointsCap});
      if (const toml::array* set = sweep.array("set")) {
        for (std::size_t i = 0; i < set->size(); ++i)
          if (auto text = readString(*set->get(i), indexPath("sweep.set", i), sink_)) def.fixedOverrides.push_back(*text);
      }
      if ((mapNode = sweep.get("map"))) {
        const toml::array* list = mapNode->as_array();
        if (!list || list->empty() || list->size() > 2) {
          sink_.error(mapNode->source(), "sweep.map", "expected one or two axis names, e.g. [\"loss\", \"delay\"]");
        } else {
          for (std::size_t i = 0; i < list->size(); ++i)
            if (auto name = readString(*list->get(i), indexPath("sweep.map", i), sink_)) mapNames.push_back(*name);
        }
      }
      sweep.finish();
    }
    const std::vector<std::string> ids = def.scenarioPath.empty() ? std::vector<std::string>{} : faultIds(def.scenarioPath);
    if (const toml::node* node = top.get("axes")) {
      const toml::array* list = node->as_array();
      if (!list) {
        sink_.error(node->source(), "axes", "expected an array of tables (one [[axes]] entry per axis), got " +
                                                describeNode(*node));
      } else {
        for (std::size_t i = 0; i < list->size(); ++i) {
          const std::string path = indexPath("axes", i);
          const toml::table* table = readTable(*list->get(i), path, sink_);
          if (!table) continue;
          TableReader axis(table, path, sink_);
          if (auto a = readAxis(axis, ids, def.axes)) def.axes.push_back(std::move(*a));
          axis.finish();
        }
      }
    }
    top.finish();
    std::vector<std::string> axisNames;
    for (const SweepAxis& a : def.axes) axisNames.push_back(a.name);
    for (std::size_t i = 0; i < mapNames.size(); ++i) {
      const auto it = std::find(axisNames.begin(), axisNames.end(), mapNames[i]);
      if (it == axisNames.end()) {
        sink_.error(mapNode->as_array()->get(i)->source(), indexPath("sweep.map", i),
                    "no axis is named \"" + mapNames[i] + "\"" + didYouMean(mapNames[i], axisNames));
      } else {
        def.mapAxes.push_back(static_cast<std::size_t>(it - axisNames.begin()));
      }
    }
    if (!mapNode)
      for (std::size_t i = 0; i < std::min<std::size_t>(2, def.axes.size()); ++i) def.mapAxes.push_back(i);
    if (def.mapAxes.size() == 2 && def.mapAxes[0] == def.mapAxes[1])
      sink_.error(mapNode->source(), "sweep.map", "the map needs two different axes");
    if (!sink_.hasErrors()) {
      double points = std::max<double>(1.0, static_cast<double>(def.seeds.size()));
      for (const SweepAxis& a : def.axes) points *= static_cast<double>(a.values.size());
      if (points > static_cast<double>(maxPoints_))
        sink_.error(root_.source(), "axes",
                    "the sweep has " + formatNumber(points) + " points, above the limit of " +
                        std::to_string(maxPoints_) + "; raise it with [sweep] max_points = N (at most " +
                        formatNumber(kMaxPointsCap) + ", about 30 kB of memory a point)");
    }
    return def;
  }

 private:
  void readSeeds(TableReader& sweep, SweepDef& def) {
    const toml::node* node = sweep.get("seeds");
    if (!node) return;
    if (const toml::array* list = node->as_array()) {
      std::set<std::uint64_t> seen;
      for (std::size_t i = 0; i < list->size(); ++i) {
        const auto seed = readInteger(*list->get(i), indexPath("sweep.seeds", i), sink_, kNonNegative);
        if (!seed) continue;
        if (!seen.insert(static_cast<std::uint64_t>(*seed)).second) {
          sink_.error(list->get(i)->source(), indexPath("sweep.seeds", i), "seed " + std::to_string(*seed) + " is listed twice");
          continue;
        }
        def.seeds.push_back(static_cast<std::uint64_t>(*seed));
      }
      if (list->empty()) sink_.error(node->source(), "sweep.seeds", "an empty list runs nothing");
    } else if (const toml::table* table = node->as_table()) {
      TableReader range(table, "sweep.seeds", sink_);
      std::int64_t from = 0, to = 0;
      const bool ok = range.require("from") && range.integer64("from", from, kNonNegative) && range.require("to") &&
                      range.integer64("to", to, kNonNegative);
      range.finish();
      if (!ok) return;
      if (to < from || to - from >= 100000) {
        sink_.error(range.get("to")->source(), "sweep.seeds.to", "expected from <= to, at most 100000 seeds");
        return;
      }
      for (std::int64_t s = from; s <= to; ++s) def.seeds.push_back(static_cast<std::uint64_t>(s));
    } else {
      sink_.error(node->source(), "sweep.seeds",
                  "expected a list of seeds or { from = A, to = B }, got " + describeNode(*node));
    }
  }

  // `faults.ID.rest` -> `faults.N.rest`, N the index of the fault with that id.
  std::optional<std::string> resolveKey(const std::string& key, const toml::node& where, const std::string& path,
                                        const std::vector<std::string>& ids) {
    if (!key.starts_with("faults.")) return key;
    const std::size_t dot = key.find('.', 7);
    const std::string id = key.substr(7, dot == std::string::npos ? std::string::npos : dot - 7);
    if (parseIndex(id)) return key;
    const auto it = std::find(ids.begin(), ids.end(), id);
    if (it == ids.end()) {
      sink_.error(where.source(), path,
                  "the base scenario has no fault \"" + id + "\"" + didYouMean(id, ids) +
                      " (fault parameters are `faults.ID.KEY` or `faults.INDEX.KEY`)");
      return std::nullopt;
    }
    return "faults." + std::to_string(it - ids.begin()) + (dot == std::string::npos ? "" : key.substr(dot));
  }

  std::optional<SweepAxis> readAxis(TableReader& axis, const std::vector<std::string>& ids,
                                    const std::vector<SweepAxis>& before) {
    SweepAxis a;
    a.sourceLine = static_cast<int>(axis.where().begin.line);
    const int errorsBefore = sink_.errorCount();
    std::string key;
    if (axis.require("key") && axis.string("key", key)) {
      if (key.empty() || key.find('=') != std::string::npos) {
        sink_.error(axis.get("key")->source(), axis.pathOf("key"), "expected a key path such as \"estimation.gamma\"");
      } else if (auto resolved = resolveKey(key, *axis.get("key"), axis.pathOf("key"), ids)) {
        a.key = *resolved;
      }
    }
    a.name = key;
    if (axis.string("name", a.name) && a.name.empty())
      sink_.error(axis.get("name")->source(), axis.pathOf("name"), "an axis name must not be empty");
    axis.string("unit", a.unit);
    static const std::set<std::string> kReserved{"index", "point", "seed", "completed", "passed", "digest", "error"};
    if (kReserved.contains(a.name))
      sink_.error(axis.get("name") ? axis.get("name")->source() : axis.where(), axis.pathOf("name"),
                  "\"" + a.name + "\" is a column of results.csv already; name the axis otherwise");
    for (const SweepAxis& b : before)
      if (b.name == a.name && !a.name.empty())
        sink_.error(axis.where(), axis.path(), "two axes are named \"" + a.name + "\"; give one a `name`");
    if (axis.require("values")) readValues(axis, a);
    if (const toml::array* labels = axis.array("labels")) {
      if (labels->size() != a.values.size()) {
        sink_.error(axis.get("labels")->source(), axis.pathOf("labels"),
                    "expected " + std::to_string(a.values.size()) + " labels, one per value, got " +
                        std::to_string(labels->size()));
      } else {
        for (std::size_t i = 0; i < labels->size(); ++i) a.labels[i] = labelText(*labels->get(i));
      }
    }
    std::set<std::string> seen;
    for (const std::string& label : a.labels)
      if (!seen.insert(label).second)
        sink_.error(axis.where(), axis.path(), "the value \"" + label + "\" appears twice on this axis");
    if (sink_.errorCount() != errorsBefore) return std::nullopt;
    return a;
  }

  void add(SweepAxis& a, std::string value, std::string label) {
    a.values.push_back(std::move(value));
    a.labels.push_back(std::move(label));
  }

  void readValues(TableReader& axis, SweepAxis& a) {
    const toml::node& node = *axis.get("values");
    const std::string path = axis.pathOf("values");
    if (const toml::array* list = node.as_array()) {
      if (list->empty()) sink_.error(node.source(), path, "an empty list runs nothing");
      for (const toml::node& v : *list) add(a, tomlText(v), labelText(v));
      return;
    }
    const toml::table* table = node.as_table();
    if (!table) {
      sink_.error(node.source(), path,
                  "expected a list of values, { from, to, steps } or { uniform = [a, b], count = N }, got " +
                      describeNode(node));
      return;
    }
    TableReader spec(table, path, sink_);
    if (spec.has("uniform")) {
      std::vector<double> range;
      int count = 0;
      std::int64_t seed = 1;
      const toml::node* uniform = spec.get("uniform");
      auto bounds = readNumberTuple(*uniform, spec.pathOf("uniform"), sink_, 2, "[low, high]");
      const bool countOk = spec.require("count") && spec.integer("count", count, {.atLeast = 1.0, .atMost = 1e6});
      spec.integer64("seed", seed, kNonNegative);
      for (std::string_view key : {"from", "to", "steps"})
        if (spec.get(key))
          sink_.error(spec.get(key)->source(), spec.pathOf(key), "`" + std::string(key) + "` and `uniform` cannot be combined");
      spec.finish();
      if (!bounds || !countOk) return;
      if ((*bounds)[1] < (*bounds)[0]) {
        sink_.error(uniform->source(), spec.pathOf("uniform"), "expected low <= high");
        return;
      }
      // The stream depends on the seed and the axis' key only, so that editing the file
      // elsewhere never changes the draws (and so the points a resumed sweep has done).
      std::uint64_t keyHash = 0xcbf29ce484222325ULL;
      for (const char c : a.key) keyHash = (keyHash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
      engine::Random random = engine::Random::stream(static_cast<std::uint64_t>(seed),
                                                     static_cast<engine::StreamPurpose>(kSweepDrawPurpose), keyHash);
      std::set<double> drawn;
      for (int i = 0; i < count; ++i) {
        const double v = tidyDraw(random.uniform((*bounds)[0], (*bounds)[1]));
        if (!drawn.insert(v).second) continue;  // a repeated draw would repeat a point
        add(a, shortestNumber(v), shortestNumber(v));
      }
      return;
    }
    const bool ok = spec.require("from") && spec.require("to") && spec.require("steps");
    const toml::node* fromNode = spec.get("from");
    const toml::node* toNode = spec.get("to");
    double from = 0, to = 0;
    int steps = 0;
    const bool valuesOk = ok && spec.number("from", from) && spec.number("to", to) &&
                          spec.integer("steps", steps, {.atLeast = 1.0, .atMost = 1e6});
    spec.finish();
    if (!valuesOk) return;
    if (steps == 1 && from != to) {
      sink_.error(spec.get("steps")->source(), spec.pathOf("steps"), "one step cannot go from `from` to `to`: use steps >= 2");
      return;
    }
    // Integer ends with a whole step give integers (robot counts, sample counts).
    const bool integers = fromNode->is_integer() && toNode->is_integer() &&
                          (steps == 1 || std::fmod(to - from, steps - 1) == 0.0);
    for (int i = 0; i < steps; ++i) {
      const double v = steps == 1 ? from : tidy(from + (to - from) * i / (steps - 1));
      const std::string text = integers ? std::to_string(static_cast<long long>(std::llround(v))) : shortestNumber(v);
      add(a, text, text);
    }
  }

  toml::table& root_;
  const std::string& path_;
  DiagnosticSink& sink_;
  std::int64_t maxPoints_ = kDefaultMaxPoints;
};

}  // namespace

SweepLoadResult loadSweepFile(const std::string& path) {
  DiagnosticSink sink(path);
  SweepLoadResult result;
  std::string text, error;
  if (!readInputFile(path, text, error)) {
    result.diagnostics.push_back(Diagnostic{Severity::kError, SourceLocation{path, 0, 0}, "", error});
    return result;
  }
  try {
    toml::table root;
    try {
      root = parseToml(text, path);
    } catch (const toml::parse_error& error) {
      sink.error(error.source(), "", "TOML syntax error: " + std::string(error.description()));
      result.diagnostics = sink.takeSorted();
      return result;
    }
    SweepDef def = SweepReader(root, path, sink).read();
    if (!sink.hasErrors()) result.sweep = std::move(def);
  } catch (const std::exception& error) {
    sink.add(Severity::kError, SourceLocation{path, 0, 0}, "", std::string("internal error while loading: ") + error.what());
  }
  result.diagnostics = sink.takeSorted();
  return result;
}

}  // namespace formsim::scenarios
