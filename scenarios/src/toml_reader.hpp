#pragma once
// Reading checked values out of a toml++ tree. Every reader reports what is wrong with the
// node it was given (located, with its key path and what was expected) and returns nothing,
// so that the caller keeps its default and goes on to find the next problem.

#include "diagnostic_sink.hpp"

#include <formsim/engine/formation_state.hpp>
#include <formsim/engine/physical_limits.hpp>

#include <toml++/toml.h>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace formsim::scenarios {

/// Limits on a number; unset members are not checked.
struct Bounds {
  std::optional<double> above = std::nullopt;    ///< value > above
  std::optional<double> atLeast = std::nullopt;  ///< value >= atLeast
  std::optional<double> atMost = std::nullopt;   ///< value <= atMost
};
inline const Bounds kPositive{.above = 0.0};
inline const Bounds kNonNegative{.atLeast = 0.0};
/// A moment of a run, from its start (engine::limits::kTime).
inline const Bounds kTime{.atLeast = 0.0, .atMost = engine::limits::kTime.max};
/// A span of a run: longer than zero, no longer than any moment.
inline const Bounds kTimeSpan{.above = 0.0, .atMost = engine::limits::kTime.max};
/// A time relative to another moment of the run (before it when negative).
inline const Bounds kRelativeTime{.atLeast = -engine::limits::kTime.max, .atMost = engine::limits::kTime.max};
/// The bounds of one of the engine's physical ranges (physical_limits.hpp).
Bounds within(const engine::limits::Range& range);

/// What `value` breaks, as "must be > 0, got -1"; empty when it is within the bounds.
std::string checkBounds(double value, const Bounds& bounds);

/// Shortest text that reads back as the same double: 0.05, 60, 1e-06.
std::string formatNumber(double value);
/// A node as a message names it: `string "fast"`, `integer 3`, `an array`, `a table`.
std::string describeNode(const toml::node& node);
/// A key as written in a key path: bare when TOML allows it bare, else quoted.
std::string pathKey(std::string_view key);
std::string joinPath(std::string_view parent, std::string_view key);
std::string indexPath(std::string_view parent, std::size_t index);

template <class E>
struct Choice {
  std::string_view name;
  E value;
};

std::optional<double> readNumber(const toml::node& node, const std::string& path,
                                 DiagnosticSink& sink, const Bounds& bounds = {});
std::optional<std::int64_t> readInteger(const toml::node& node, const std::string& path,
                                        DiagnosticSink& sink, const Bounds& bounds = {});
/// An integer that also fits an `int`.
std::optional<int> readInt(const toml::node& node, const std::string& path, DiagnosticSink& sink,
                           const Bounds& bounds = {});
std::optional<bool> readBool(const toml::node& node, const std::string& path, DiagnosticSink& sink);
std::optional<std::string> readString(const toml::node& node, const std::string& path,
                                      DiagnosticSink& sink);
/// An array of exactly `count` numbers; `shape` names it in messages, e.g. "[x, y]".
/// `bounds`, when given, holds one Bounds per element.
std::optional<std::vector<double>> readNumberTuple(const toml::node& node, const std::string& path,
                                                   DiagnosticSink& sink, std::size_t count,
                                                   std::string_view shape,
                                                   std::span<const Bounds> bounds = {});
/// A point [x, y]; both coordinates within the world's range (physical_limits.hpp).
std::optional<engine::Vec2> readVec2(const toml::node& node, const std::string& path,
                                     DiagnosticSink& sink);
/// [x, y] points; each bad point is reported, and any makes the whole list missing.
std::optional<std::vector<engine::Vec2>> readVec2List(const toml::node& node,
                                                      const std::string& path,
                                                      DiagnosticSink& sink);
/// The bounds of a pose [x, y, heading]: coordinates, then an angle.
std::span<const Bounds> poseBounds();
const toml::table* readTable(const toml::node& node, const std::string& path, DiagnosticSink& sink);
const toml::array* readArray(const toml::node& node, const std::string& path, DiagnosticSink& sink);
/// One of `names`, with a "did you mean" for a near miss.
std::optional<std::string> readChoiceName(const toml::node& node, const std::string& path,
                                          DiagnosticSink& sink, std::span<const std::string> names);

template <class E>
std::optional<E> readChoice(const toml::node& node, const std::string& path, DiagnosticSink& sink,
                            std::initializer_list<Choice<E>> choices) {
  std::vector<std::string> names;
  for (const Choice<E>& c : choices) names.emplace_back(c.name);
  const std::optional<std::string> name = readChoiceName(node, path, sink, names);
  if (!name) return std::nullopt;
  for (const Choice<E>& c : choices) {
    if (c.name == *name) return c.value;
  }
  return std::nullopt;
}

/// Reads the keys of one table and, at `finish()`, reports every key it was never asked
/// for as unknown, with a suggestion among those it was asked for. Readers therefore ask
/// for every key the table may hold, whether or not it is used in the case at hand.
class TableReader {
 public:
  /// `table` may be null: an absent table, whose every key takes its default.
  TableReader(const toml::table* table, std::string path, DiagnosticSink& sink);
  TableReader(const TableReader&) = delete;
  TableReader& operator=(const TableReader&) = delete;

  const std::string& path() const { return path_; }
  std::string pathOf(std::string_view key) const { return joinPath(path_, key); }
  /// Where the table itself starts; empty for an absent table (then the whole file).
  const toml::source_region& where() const;
  DiagnosticSink& sink() { return sink_; }
  bool present() const { return table_ != nullptr; }
  /// The table itself, for tables whose keys are names (robot types, edge weights) rather
  /// than a fixed set; such a reader is not `finish()`ed.
  const toml::table* table() const { return table_; }

  /// The key's node, or null; either way the key counts as known.
  const toml::node* get(std::string_view key);
  bool has(std::string_view key) const;

  // Each of these assigns `out` and returns true only when the key is present and valid.
  bool number(std::string_view key, double& out, const Bounds& bounds = {});
  bool integer(std::string_view key, int& out, const Bounds& bounds = {});
  bool integer64(std::string_view key, std::int64_t& out, const Bounds& bounds = {});
  bool boolean(std::string_view key, bool& out);
  bool string(std::string_view key, std::string& out);
  bool vec2(std::string_view key, engine::Vec2& out);
  /// Three numbers, element i within bounds[i] when bounds are given.
  bool vec3(std::string_view key, Eigen::Vector3d& out, std::string_view shape,
            std::span<const Bounds> bounds = {});
  template <class E>
  bool choice(std::string_view key, E& out, std::initializer_list<Choice<E>> choices) {
    const toml::node* node = get(key);
    if (!node) return false;
    const std::optional<E> value = readChoice(*node, pathOf(key), sink_, choices);
    if (value) out = *value;
    return value.has_value();
  }
  /// A sub-table (null when absent or not a table, the latter reported).
  const toml::table* table(std::string_view key);
  const toml::array* array(std::string_view key);

  /// Reports "missing required key" at the table when `key` is absent; true when present.
  bool require(std::string_view key);
  /// Warns when `key` is present but has no effect, saying why (e.g. `when kind = "line"`).
  void warnIgnored(std::string_view key, std::string_view why);
  /// Reports every key not asked for.
  void finish();

 private:
  const toml::table* table_;
  std::string path_;
  DiagnosticSink& sink_;
  std::vector<std::string> known_;
};

}  // namespace formsim::scenarios
