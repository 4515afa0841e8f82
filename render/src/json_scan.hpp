#pragma once
// Just enough JSON to read a run's summary.json: a small recursive-descent parser into
// a tree. The figure needs two fields, so a JSON library would be a dependency for
// little; this reads any well-formed file and says where a broken one breaks.

#include <string>
#include <string_view>
#include <vector>

namespace formsim::render {

struct JsonValue {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> items;  ///< array elements
  // Object members in file order, as two parallel lists: a pair<string, JsonValue>
  // would need JsonValue complete here, a vector does not.
  std::vector<std::string> keys;
  std::vector<JsonValue> values;

  /// The member called `key`, or nullptr (also when this is not an object).
  const JsonValue* find(std::string_view key) const;
  /// The member as a number or string, or `fallback` when absent or of another type.
  double numberOr(std::string_view key, double fallback) const;
  std::string stringOr(std::string_view key, std::string fallback) const;
};

/// Parses `text`; on failure `error` gives the line and column.
bool parseJson(std::string_view text, JsonValue& out, std::string& error);

}  // namespace formsim::render
