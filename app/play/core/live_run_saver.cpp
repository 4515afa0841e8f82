#include "core/live_run_saver.hpp"

#include <formsim/scenarios/fault_writer.hpp>
#include <formsim/scenarios/output_files.hpp>
#include <formsim/scenarios/overrides.hpp>

#include <toml++/toml.h>

#include <cctype>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

namespace formsim::play {

namespace {


toml::table holdTable(const engine::ReferenceHold& h) {
  toml::table out;
  out.insert("at", h.t);
  if (h.release) {
    out.insert("release", true);
  } else {
    out.insert("position", toml::array{h.position.x(), h.position.y()});
    out.insert("theta", h.theta);
  }
  return out;
}

// The table at `key`, made if absent; null when the key holds something else.
toml::table* tableAt(toml::table& parent, const char* key) {
  if (!parent.contains(key)) parent.insert(key, toml::table{});
  return parent.get(key)->as_table();
}

toml::array* arrayAt(toml::table& parent, const char* key) {
  if (!parent.contains(key)) parent.insert(key, toml::array{});
  return parent.get(key)->as_array();
}

// The shortest text that reads back to the float `token` (0.050000000000000003 -> 0.05);
// `token` itself when it is no float (an integer, a date, a digit-grouped number).
std::string shortestFloat(const std::string& token) {
  const bool isFloat = token.find_first_of(".eE") != std::string::npos && token.find('_') == std::string::npos &&
                       token.find(':') == std::string::npos;
  if (!isFloat) return token;
  char* parsedEnd = nullptr;
  const double value = std::strtod(token.c_str(), &parsedEnd);
  if (parsedEnd != token.c_str() + token.size()) return token;
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string shortest(buffer, r.ptr);
  // TOML floats need a fraction or an exponent.
  if (shortest.find_first_of(".eEn") == std::string::npos) shortest += ".0";
  return std::strtod(shortest.c_str(), nullptr) == value ? shortest : token;
}

// The value part of a key line (after its '='), each number outside strings made shortest.
void appendShortestValues(std::string_view line, std::size_t eq, std::string& out) {
  char quote = 0;
  for (std::size_t k = eq + 1; k < line.size();) {
    const char c = line[k];
    if (quote) {
      out += c;
      if (c == '\\' && quote == '"' && k + 1 < line.size()) {
        out += line[k + 1];
        k += 2;
        continue;
      }
      if (c == quote) quote = 0;
      ++k;
      continue;
    }
    const bool starts = (c >= '0' && c <= '9') ||
                        ((c == '-' || c == '+') && k + 1 < line.size() && line[k + 1] >= '0' && line[k + 1] <= '9');
    const bool boundary = k == eq + 1 || line[k - 1] == ' ' || line[k - 1] == '[' || line[k - 1] == ',';
    if (c == '\'' || c == '"') quote = c;
    if (quote || !starts || !boundary) {
      out += c;
      ++k;
      continue;
    }
    std::size_t e = k + 1;
    while (e < line.size() && (std::isalnum(static_cast<unsigned char>(line[e])) || line[e] == '.' ||
                               line[e] == '-' || line[e] == '+' || line[e] == '_'))
      ++e;
    out += shortestFloat(std::string(line.substr(k, e - k)));
    k = e;
  }
}

// toml++ prints every float with 17 significant digits (0.050000000000000003). Rewrite
// each float of the values, outside strings, in the shortest form that reads back to
// the same double (0.05), so that the saved file stays exact and readable.
std::string shortestFloats(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t newline = text.find('\n', i);
    const std::size_t end = newline == std::string::npos ? text.size() : newline + 1;
    const std::string_view line(text.data() + i, end - i);
    i = end;
    // Values only: after the first '=' of a key line; headers, comments and keys stay.
    const std::size_t eq = line.find('=');
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#' || line[first] == '[' || eq == std::string_view::npos) {
      out.append(line);
      continue;
    }
    out.append(line.substr(0, eq + 1));
    appendShortestValues(line, eq, out);
  }
  return out;
}

// Every fault of the run, written from its definition: the scenario's own in file order
// (an end set live is a fixed duration), then the live ones. A fault cancelled before it
// started stays in its place, so that every later fault keeps the streams of its index,
// but starts after the end of the run.
void writeFaults(const LiveSession& session, toml::table& root) {
  const engine::Simulation& sim = session.simulation();
  const auto& schedule = session.scheduler().schedule();
  toml::array faults;
  for (std::size_t i = 0; i < schedule.size(); ++i) {
    faults::FaultDef def = schedule[i].def;
    if (schedule[i].cancelled()) {
      def.at = faults::TimeSpec{static_cast<double>(sim.def().totalSamples() + 1) * sim.def().controllerPeriod()};
      def.duration.reset();
    }
    faults.push_back(scenarios::faultEntry(def));
  }
  root.erase("faults");
  if (!faults.empty()) root.insert("faults", std::move(faults));
}

// The comment that opens a saved run: where it came from, when, and how it replays.
std::string savedHeader(const scenarios::ScenarioDef& scenario, double reachedTime) {
  std::ostringstream out;
  char when[64];
  std::snprintf(when, sizeof when, "%.2f", reachedTime);
  out << "# Saved by `formsim play` from " << scenario.sourcePath << " at t = " << when << " s";
  for (const std::string& o : scenario.overrides) out << " --set " << o;
  out << ".\n"
      << "# Replays the live run exactly: live actions are the [[faults]] whose ids start with "
         "\"live\"\n"
      << "# and the [[trajectory.holds]]. Written by toml++: the original comments and layout are "
         "lost.\n\n";
  return out.str();
}

}  // namespace

bool liveRunToml(const LiveSession& session, std::string& text, std::string& error) {
  const scenarios::ScenarioDef& scenario = session.scenario();
  toml::table root;
  try {
    root = toml::parse_file(scenario.sourcePath);
  } catch (const toml::parse_error& e) {
    error = "cannot read " + scenario.sourcePath + " again: " + std::string(e.description());
    return false;
  }
  // The overrides were checked when the scenario loaded; a problem now is a changed file.
  if (const auto problems = scenarios::applyOverrides(root, scenario.overrides);
      !problems.empty()) {
    error = problems.front().format();
    return false;
  }

  const engine::Simulation& sim = session.simulation();
  const double period = sim.def().controllerPeriod();
  writeFaults(session, root);

  if (!session.liveHolds().empty()) {
    toml::table* trajectory = tableAt(root, "trajectory");
    toml::array* holds = trajectory ? arrayAt(*trajectory, "holds") : nullptr;
    if (!holds) {
      error = "`trajectory.holds` in " + scenario.sourcePath + " is not an array of tables";
      return false;
    }
    for (const engine::ReferenceHold& h : session.liveHolds()) holds->push_back(holdTable(h));
  }

  // A run stopped early replays to the same sample.
  const std::int64_t reached = sim.sample();
  if (reached > 0 && reached < sim.def().totalSamples()) {
    toml::table* simulation = tableAt(root, "simulation");
    if (!simulation) {
      error = "`simulation` in " + scenario.sourcePath + " is not a table";
      return false;
    }
    simulation->insert_or_assign("duration", static_cast<double>(reached) * period);
  }

  std::ostringstream body;
  body << toml::toml_formatter(root) << "\n";
  text = shortestFloats(savedHeader(scenario, static_cast<double>(reached) * period) + body.str());
  return true;
}

bool saveLiveRun(const LiveSession& session, const std::filesystem::path& file,
                 std::string& error) {
  std::string text;
  if (!liveRunToml(session, text, error)) return false;
  return scenarios::writeFileAtomically(file, text, error);
}

}  // namespace formsim::play
