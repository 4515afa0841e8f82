#include <formsim/scenarios/overrides.hpp>
#include <formsim/scenarios/toml_parse.hpp>

#include "diagnostic_sink.hpp"
#include "toml_reader.hpp"

#include <charconv>
#include <memory>
#include <optional>
#include <vector>

namespace formsim::scenarios {

namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> splitPath(std::string_view path) {
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    segments.emplace_back(trim(path.substr(start, dot - start)));
    if (dot == std::string_view::npos) {
      break;
    }
    start = dot + 1;
  }
  return segments;
}

std::optional<std::size_t> parseIndex(std::string_view segment) {
  std::size_t index = 0;
  const auto result = std::from_chars(segment.data(), segment.data() + segment.size(), index);
  if (result.ec != std::errc() || result.ptr != segment.data() + segment.size()) {
    return std::nullopt;
  }
  return index;
}

// How the entries of an array are called in messages: `faults` -> "fault", `expect` ->
// "expect entry", `world.walls` -> "wall".
std::string entryName(const std::string& path, const std::string& last) {
  if (path == "expect") return "expect entry";
  if (last.size() > 1 && last.back() == 's') return last.substr(0, last.size() - 1);
  return last + " entry";
}

std::string basicString(std::string_view text) {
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

// The value as a one-key document named "--set ARGUMENT", so that the node carries that
// source and every later message about it names the argument it came from. Text that is
// not a single TOML value becomes a string: `--set robots.0.role=leader` needs no quotes.
toml::table parseValue(std::string_view text, const std::string& argument) {
  const std::string name = std::string(kOverrideSource) + " " + argument;
  try {
    toml::table doc = parseToml("v = " + std::string(text), name);
    if (doc.size() == 1 && doc.contains("v")) {
      return doc;
    }
  } catch (const toml::parse_error&) {
  }
  return parseToml("v = " + basicString(text), name);
}

class OverrideApplier {
 public:
  OverrideApplier(const std::string& text, DiagnosticSink& sink) : text_(text), sink_(sink) {}

  void apply(toml::table& root) {
    const std::size_t eq = text_.find('=');
    const std::string_view key =
        eq == std::string::npos ? std::string_view() : trim(std::string_view(text_).substr(0, eq));
    if (key.empty()) {
      fail("", "expected key.path=value, got \"" + text_ + "\"");
      return;
    }
    const std::vector<std::string> segments = splitPath(key);
    if (segments.size() > kMaxKeyParts) {
      fail("", "a key path of " + std::to_string(segments.size()) + " parts; at most " +
                   std::to_string(kMaxKeyParts) + " are read");
      return;
    }
    for (const std::string& segment : segments) {
      if (segment.empty()) {
        fail(std::string(key), "empty segment in key path \"" + std::string(key) + "\"");
        return;
      }
    }
    toml::table valueDoc = parseValue(trim(std::string_view(text_).substr(eq + 1)), text_);
    toml::node& value = *valueDoc.get("v");

    toml::node* current = &root;
    std::string path;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const std::string& segment = segments[i];
      const bool last = i + 1 == segments.size();
      const std::string parentPath = path;
      path = path.empty() ? segment : path + "." + segment;
      if (toml::table* table = current->as_table()) {
        if (last) {
          const toml::source_region where = value.source();
          std::move(value).visit([&](auto&& concrete) {
            table->insert_or_assign(toml::key(segment, where),
                                    std::forward<decltype(concrete)>(concrete));
          });
          return;
        }
        toml::node* child = table->get(segment);
        if (!child && parseIndex(segments[i + 1])) {
          // `faults.0.delay` on a file without [[faults]]: an entry that is not there,
          // not a table named "0" for the loader to puzzle over. Index 0 as the last
          // segment creates the array with that one entry, as an index at the end appends.
          if (segments[i + 1] != "0" || i + 2 != segments.size()) {
            fail(path + "." + segments[i + 1], "the scenario has no " + entryName(path, segment) + " " +
                                                   segments[i + 1] + ": it has no `" + path + "` at all");
            return;
          }
          child = &table->insert(toml::key(segment, value.source()), toml::array{}).first->second;
        }
        if (!child) {
          child = &table->insert(toml::key(segment, value.source()), toml::table{}).first->second;
        }
        current = child;
      } else if (toml::array* array = current->as_array()) {
        const std::optional<std::size_t> index = parseIndex(segment);
        if (!index) {
          fail(path, "`" + parentPath + "` is an array: expected an index, got `" + segment + "`");
          return;
        }
        // An index equal to the count appends an entry: the value itself at the end of
        // the path, else a new table for the rest of the path to fill.
        const bool appendsTable = *index == array->size() && !last && !parseIndex(segments[i + 1]) &&
                                  (array->empty() || array->back().is_table());
        if (appendsTable) array->push_back(toml::table{});
        if (*index > array->size() || (*index == array->size() && !last)) {
          const std::string name = entryName(parentPath, segments[i - 1]);
          fail(path, "the scenario has no " + name + " " + segment + ": `" + parentPath + "` has " +
                         std::to_string(array->size()) + (array->size() == 1 ? " entry" : " entries") +
                         (last ? " (an index equal to that count appends one)" : ""));
          return;
        }
        if (last) {
          std::move(value).visit([&](auto&& concrete) {
            if (*index == array->size()) {
              array->push_back(std::forward<decltype(concrete)>(concrete));
            } else {
              array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(*index),
                             std::forward<decltype(concrete)>(concrete));
            }
          });
          return;
        }
        current = array->get(*index);
      } else {
        fail(path, "cannot set `" + std::string(key) + "`: `" + parentPath + "` is " +
                       describeNode(*current) + ", not a table or an array");
        return;
      }
    }
  }

 private:
  void fail(const std::string& keyPath, std::string message) {
    sink_.add(Severity::kError, SourceLocation{std::string(kOverrideSource), 0, 0, text_}, keyPath,
              std::move(message));
  }

  const std::string& text_;
  DiagnosticSink& sink_;
};

}  // namespace

std::vector<Diagnostic> applyOverrides(toml::table& root,
                                       std::span<const std::string> overrides) {
  DiagnosticSink sink{std::string(kOverrideSource)};
  for (const std::string& text : overrides) {
    OverrideApplier(text, sink).apply(root);
  }
  return sink.takeSorted();
}

}  // namespace formsim::scenarios
