#include "core/toml_overrides.hpp"

#include <charconv>
#include <optional>
#include <string_view>
#include <vector>

namespace formsim::play {

namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::optional<std::size_t> parseIndex(std::string_view segment) {
  std::size_t index = 0;
  const auto result = std::from_chars(segment.data(), segment.data() + segment.size(), index);
  if (result.ec != std::errc() || result.ptr != segment.data() + segment.size())
    return std::nullopt;
  return index;
}

std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      constexpr char kHex[] = "0123456789ABCDEF";
      out += "\\u00";
      out += kHex[(c >> 4) & 0xF];
      out += kHex[c & 0xF];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// The value as TOML, or as a plain string when it is not a single TOML value.
toml::table parseValue(std::string_view text) {
  try {
    toml::table doc = toml::parse("v = " + std::string(text), std::string_view("--set"));
    if (doc.size() == 1 && doc.contains("v")) return doc;
  } catch (const toml::parse_error&) {
  }
  return toml::parse("v = " + quoted(text), std::string_view("--set"));
}

bool applyOne(toml::table& root, const std::string& text, std::string& error) {
  const std::size_t eq = text.find('=');
  const std::string_view key =
      eq == std::string::npos ? std::string_view() : trim(std::string_view(text).substr(0, eq));
  if (key.empty()) {
    error = "expected key.path=value, got \"" + text + "\"";
    return false;
  }
  std::vector<std::string> segments;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    segments.emplace_back(trim(key.substr(start, dot - start)));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  toml::table valueDoc = parseValue(trim(std::string_view(text).substr(eq + 1)));
  toml::node& value = *valueDoc.get("v");
  toml::node* current = &root;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string& segment = segments[i];
    const bool last = i + 1 == segments.size();
    if (toml::table* table = current->as_table()) {
      if (last) {
        std::move(value).visit(
            [&](auto&& v) { table->insert_or_assign(segment, std::forward<decltype(v)>(v)); });
        return true;
      }
      toml::node* child = table->get(segment);
      if (!child) child = &table->insert(segment, toml::table{}).first->second;
      current = child;
    } else if (toml::array* array = current->as_array()) {
      const std::optional<std::size_t> index = parseIndex(segment);
      if (!index || *index > array->size() || (*index == array->size() && !last)) {
        error = "--set " + text + ": no entry " + segment;
        return false;
      }
      if (last) {
        std::move(value).visit([&](auto&& v) {
          if (*index == array->size()) {
            array->push_back(std::forward<decltype(v)>(v));
          } else {
            array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(*index),
                           std::forward<decltype(v)>(v));
          }
        });
        return true;
      }
      current = array->get(*index);
    } else {
      error = "--set " + text + ": " + segment + " is inside a value";
      return false;
    }
  }
  return true;
}

}  // namespace

bool applyOverrides(toml::table& root, std::span<const std::string> overrides, std::string& error) {
  for (const std::string& text : overrides)
    if (!applyOne(root, text, error)) return false;
  return true;
}

}  // namespace formsim::play
