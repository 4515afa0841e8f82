#include "core/input_script.hpp"
#include <formsim/scenarios/toml_parse.hpp>

#include "core/fault_form.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace formsim::play {

namespace {

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> integer(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno != 0 || v < -1000000000L || v > 1000000000L)
    return std::nullopt;
  return static_cast<int>(v);
}

// "3->5" as two robot ids.
std::optional<std::pair<int, int>> link(const std::string& text) {
  const auto arrow = text.find("->");
  if (arrow == std::string::npos) return std::nullopt;
  const auto from = integer(text.substr(0, arrow));
  const auto to = integer(text.substr(arrow + 2));
  if (!from || !to) return std::nullopt;
  return std::pair{*from, *to};
}

bool isNumber(const std::string& atom) {
  char* end = nullptr;
  std::strtod(atom.c_str(), &end);
  return !atom.empty() && end == atom.c_str() + atom.size();
}

bool atomChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == ':' || c == '<' ||
         c == '>' || c == '+' || c == '-';
}

// A KEY=VALUE value as TOML: bare words quoted (sensor -> "sensor", [1->2] -> ["1->2"]),
// numbers, booleans, quoted strings and brackets as written.
std::string tomlValue(const std::string& value) {
  std::string out;
  for (std::size_t i = 0; i < value.size();) {
    const char c = value[i];
    if (c == '"' || c == '\'') {
      const std::size_t close = value.find(c, i + 1);
      const std::size_t end = close == std::string::npos ? value.size() : close + 1;
      out += value.substr(i, end - i);
      i = end;
    } else if (atomChar(c)) {
      std::size_t end = i;
      while (end < value.size() && atomChar(value[end])) ++end;
      const std::string atom = value.substr(i, end - i);
      out += isNumber(atom) || atom == "true" || atom == "false" ? atom : "\"" + atom + "\"";
      i = end;
    } else {
      out += c;
      ++i;
    }
  }
  return out;
}

// "kind=sensor targets=[3] drift=[0.01, 0, 0]" as TOML lines; the problem, or "".
std::string keyValueToml(const std::string& text, std::string& toml) {
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i == text.size()) break;
    const std::size_t eq = text.find('=', i);
    if (eq == std::string::npos || eq == i) return "expected KEY=VALUE, got `" + text.substr(i) + "`";
    const std::string key = text.substr(i, eq - i);
    for (char c : key)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return "`" + key + "` is not a key";
    // The value runs to a space outside brackets and quotes.
    std::size_t end = eq + 1;
    int depth = 0;
    char quote = 0;
    for (; end < text.size(); ++end) {
      const char c = text[end];
      if (quote) {
        quote = c == quote ? 0 : quote;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '[' || c == '{') {
        ++depth;
      } else if (c == ']' || c == '}') {
        --depth;
      } else if (depth <= 0 && std::isspace(static_cast<unsigned char>(c))) {
        break;
      }
    }
    const std::string value = text.substr(eq + 1, end - eq - 1);
    if (value.empty()) return "`" + key + "=` has no value";
    toml += key + " = " + tomlValue(value) + "\n";
    i = end;
  }
  return {};
}

class LineParser {
 public:
  LineParser(const std::vector<std::string>& w, const std::string& line, ScriptEvent& e)
      : w_(w), line_(line), e_(e) {}

  // Returns the problem with the line, or an empty string.
  std::string parse() {
    if (w_.empty()) return "expected t=SECONDS or frame=N";
    const std::string& when = w_[0];
    if (when.rfind("t=", 0) == 0) {
      const auto t = number(when.substr(2));
      if (!t || *t < 0) return "`" + when + "`: expected t=SECONDS with SECONDS >= 0";
      e_.t = *t;
    } else if (when.rfind("frame=", 0) == 0) {
      e_.relativeFrame = when.size() > 6 && when[6] == '+';
      const auto f = integer(when.substr(e_.relativeFrame ? 7 : 6));
      if (!f || *f < 0) return "`" + when + "`: expected frame=N or frame=+N with N >= 0";
      e_.atFrame = true;
      e_.frame = *f;
    } else {
      return "`" + when + "`: a line starts with t=SECONDS or frame=N";
    }
    if (w_.size() < 2) return "expected a command after `" + when + "`";
    const std::string& command = w_[1];
    if (command == "key") return parseKey();
    if (command == "click" || command == "drag" || command == "click_px") {
      e_.command = command == "click"  ? ScriptCommand::kClick
                   : command == "drag" ? ScriptCommand::kDrag
                                       : ScriptCommand::kClickPx;
      if (!args(2, 2)) return "`" + command + "` takes X Y";
      const auto x = number(w_[2]), y = number(w_[3]);
      if (!x || !y) return "`" + command + "`: X and Y must be numbers";
      e_.x = *x;
      e_.y = *y;
      return {};
    }
    if (command == "action") return parseAction();
    if (command == "inject") return parseInject();
    if (command == "mouse_down" || command == "mouse_move" || command == "mouse_up" ||
        command == "wheel") {
      return parsePointer(command);
    }
    if (command == "speed") {
      e_.command = ScriptCommand::kSpeed;
      const auto s = args(1, 1) ? number(w_[2]) : std::nullopt;
      if (!s || *s < 0.1 || *s > 32) return "`speed` takes a number from 0.1 to 32";
      e_.speed = *s;
      return {};
    }
    if (command == "select") {
      e_.command = ScriptCommand::kSelect;
      const auto id = args(1, 1) ? integer(w_[2]) : std::nullopt;
      if (!id) return "`select` takes a robot id";
      e_.robotId = *id;
      return {};
    }
    if (command == "save") {
      e_.command = ScriptCommand::kSave;
      if (!args(0, 1)) return "`save` takes at most a file name";
      if (w_.size() == 3) e_.file = w_[2];
      return {};
    }
    if (command == "screenshot") {
      e_.command = ScriptCommand::kScreenshot;
      if (!args(1, 1)) return "`screenshot` takes a file name";
      e_.file = w_[2];
      return {};
    }
    if (command == "quit") {
      e_.command = ScriptCommand::kQuit;
      return args(0, 0) ? std::string() : "`quit` takes no arguments";
    }
    return "unknown command `" + command +
           "` (key, click, click_px, action, inject, drag, speed, select, save, screenshot, quit, "
           "mouse_down, mouse_move, mouse_up, wheel)";
  }

 private:
  bool args(std::size_t least, std::size_t most) const {
    return w_.size() >= 2 + least && w_.size() <= 2 + most;
  }

  std::string parsePointer(const std::string& command) {
    e_.command = command == "mouse_down"   ? ScriptCommand::kMouseDown
                 : command == "mouse_move" ? ScriptCommand::kMouseMove
                 : command == "mouse_up"   ? ScriptCommand::kMouseUp
                                           : ScriptCommand::kWheel;
    auto button = [this](const std::string& name) {
      if (name == "left")
        e_.button = 0;
      else if (name == "right")
        e_.button = 1;
      else if (name == "middle")
        e_.button = 2;
      else
        return false;
      return true;
    };
    if (e_.command == ScriptCommand::kMouseUp) {
      e_.x = e_.y = -1.0;  // stays where it is
      if (!args(0, 1) || (w_.size() == 3 && !button(w_[2])))
        return "`mouse_up` takes [left|right|middle]";
      return {};
    }
    const std::size_t most = e_.command == ScriptCommand::kMouseMove ? 2 : 3;
    if (!args(2, most)) {
      return e_.command == ScriptCommand::kWheel
                 ? "`wheel` takes X Y CLICKS"
                 : "`" + command + "` takes X Y" + (most == 3 ? " [left|right|middle]" : "");
    }
    const auto x = number(w_[2]), y = number(w_[3]);
    if (!x || !y) return "`" + command + "`: X and Y must be numbers";
    e_.x = *x;
    e_.y = *y;
    if (e_.command == ScriptCommand::kWheel) {
      const auto clicks = w_.size() == 5 ? number(w_[4]) : std::nullopt;
      if (!clicks) return "`wheel` takes X Y CLICKS";
      e_.speed = *clicks;
    } else if (w_.size() == 5 && !button(w_[4])) {
      return "button must be left, right or middle, got `" + w_[4] + "`";
    }
    return {};
  }

  std::string parseKey() {
    e_.command = ScriptCommand::kKey;
    if (!args(1, 1)) return "`key` takes one key name";
    std::string name = w_[2];
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    const auto& names = scriptKeyNames();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : " ") + n;
      return "unknown key `" + w_[2] + "` (keys: " + list + ")";
    }
    e_.key = name;
    return {};
  }

  std::string parseAction() {
    e_.command = ScriptCommand::kAction;
    if (w_.size() < 3) return "`action` takes an action name";
    const auto kind = actionFromName(w_[2]);
    if (!kind)
      return "unknown action `" + w_[2] +
             "` (kill, restore, leader, intelligent, simple, drop, restore_link, hold, release)";
    LiveAction& a = e_.action;
    a.kind = *kind;
    const std::size_t n = w_.size() - 3;  // arguments after the name
    switch (*kind) {
      case ActionKind::kDropLink:
      case ActionKind::kRestoreLink: {
        const auto l = n >= 1 && n <= 2 ? link(w_[3]) : std::nullopt;
        if (!l) return "`" + w_[2] + "` takes FROM->TO [estimation|control]";
        a.link.fromId = l->first;
        a.link.toId = l->second;
        if (n == 2) {
          if (w_[4] == "estimation") {
            a.link.graph = engine::GraphKind::kEstimation;
          } else if (w_[4] == "control") {
            a.link.graph = engine::GraphKind::kControl;
          } else {
            return "graph must be estimation or control, got `" + w_[4] + "`";
          }
        }
        return {};
      }
      case ActionKind::kHoldReference: {
        if (n < 2 || n > 3) return "`hold` takes X Y [THETA]";
        const auto x = number(w_[3]), y = number(w_[4]);
        const auto theta = n == 3 ? number(w_[5]) : std::optional<double>(0.0);
        if (!x || !y || !theta) return "`hold`: X, Y and THETA must be numbers";
        a.position = {*x, *y};
        a.theta = *theta;
        return {};
      }
      case ActionKind::kReleaseReference:
        return n == 0 ? std::string() : "`release` takes no arguments";
      default: {
        const auto id = n == 1 ? integer(w_[3]) : std::nullopt;
        if (!id) return "`" + w_[2] + "` takes a robot id";
        a.robotId = *id;
        return {};
      }
    }
  }

  // The rest of the line, KEY=VALUE words or a TOML inline table, read as a [[faults]]
  // entry and filled into a fault form, so that a bad key is found before the window opens.
  std::string parseInject() {
    e_.command = ScriptCommand::kInject;
    const std::size_t at = line_.find("inject");
    std::string rest = line_.substr(at + 6);
    rest.erase(0, rest.find_first_not_of(" \t"));
    rest.erase(rest.find_last_not_of(" \t\r") + 1);
    if (rest.empty()) return "`inject` takes a fault entry: KEY=VALUE words or a TOML inline table";
    std::string text;
    if (rest.front() == '{') {
      text = "entry = " + rest + "\n";
    } else if (std::string problem = keyValueToml(rest, text); !problem.empty()) {
      return "`inject`: " + problem;
    }
    try {
      toml::table parsed = scenarios::parseToml(text);
      e_.entry = rest.front() == '{' && parsed["entry"].is_table() ? *parsed["entry"].as_table() : parsed;
    } catch (const toml::parse_error& error) {
      return "`inject`: not a fault entry: " + std::string(error.description());
    }
    FaultForm form;
    std::string problems;
    for (const FormProblem& p : form.fill(e_.entry)) problems += (problems.empty() ? "" : "; ") + p.message;
    return problems.empty() ? std::string() : "`inject`: " + problems;
  }

  const std::vector<std::string>& w_;
  const std::string& line_;
  ScriptEvent& e_;
};

}  // namespace

const std::vector<std::string>& scriptKeyNames() {
  static const std::vector<std::string> kNames = {
      "space", "s", "plus", "minus", "r",   "f",      "h", "k", "u",      "l",
      "i",     "o", "d",    "g",     "tab", "escape", "0", "v", "ctrl+s", "ctrl+q"};
  return kNames;
}

ScriptParse parseScript(const std::string& text, const std::string& sourceName) {
  ScriptParse out;
  std::istringstream in(text);
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    const std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    ScriptEvent event;
    event.line = lineNumber;
    const std::string problem = LineParser(w, line, event).parse();
    if (!problem.empty()) {
      out.errors.push_back(sourceName + ":" + std::to_string(lineNumber) + ": " + problem);
      continue;
    }
    out.events.push_back(std::move(event));
  }
  return out;
}

ScriptParse parseScriptFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ScriptParse out;
    out.errors.push_back(path + ": cannot read the script");
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseScript(text.str(), path);
}

}  // namespace formsim::play
