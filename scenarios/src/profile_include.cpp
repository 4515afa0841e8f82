#include "profile_include.hpp"
#include <formsim/scenarios/toml_parse.hpp>

#include "toml_reader.hpp"

#include <formsim/scenarios/input_file.hpp>
#include <formsim/scenarios/interrupt.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <utility>
#include <vector>

namespace formsim::scenarios {

namespace {

// A profile that includes a profile that includes ...: deeper than this is a mistake, and
// the bound keeps a long chain of distinct files from exhausting the stack.
constexpr std::size_t kMaxIncludeDepth = 8;

constexpr std::string_view kProfileTable = "profile";

// All the profiles one scenario may pull in, and their text in all: far more than a lab's
// layered profiles need, and small enough that loading them stays quick.
constexpr std::size_t kMaxIncludedFiles = 64;
constexpr std::size_t kMaxIncludedBytes = 8u << 20;

// What the profiles of one scenario have cost so far. Each file is read once: a profile
// included a second time (two profiles that both include a third) would add nothing, since
// merging only adds missing keys and every key of the first merge is there already; and
// reading it again is what makes a fan-out of includes grow as a power of its width.
struct IncludeBudget {
  std::set<std::string> read;
  std::vector<std::string> files;  // as named, in the order read
  std::size_t bytes = 0;
};

struct IncludeName {
  std::string name;
  toml::source_region where;
};

// Moves into `into` every key of `from` that it lacks; a table present in both merges key
// by key. Moving (not copying) keeps each node's source position, so that messages about
// a key from the profile point into the profile.
void mergeMissing(toml::table& into, toml::table& from) {
  for (auto&& [key, node] : from) {
    toml::node* mine = into.get(key.str());
    if (!mine) {
      // A profile's own [profile] table describes it; it is not part of the scenario.
      if (key.str() == kProfileTable) continue;
      into.insert(key, std::move(node));
    } else if (mine->is_table() && node.is_table()) {
      mergeMissing(*mine->as_table(), *node.as_table());
    }
  }
}

std::vector<IncludeName> includeNames(const toml::node& node, DiagnosticSink& sink) {
  std::vector<IncludeName> names;
  const std::string expected = "expected a profile file name or an array of them, got ";
  if (const auto name = node.value<std::string>()) {
    names.push_back({*name, node.source()});
  } else if (const toml::array* list = node.as_array()) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      const toml::node& element = *list->get(i);
      if (const auto name = element.value<std::string>()) {
        names.push_back({*name, element.source()});
      } else {
        sink.error(element.source(), indexPath("include", i), "expected a file name, got " + describeNode(element));
      }
    }
  } else {
    sink.error(node.source(), "include", expected + describeNode(node));
  }
  return names;
}

// The file as one name however it is spelled (`a/../b.toml`, a link), for the budget.
std::string identity(const std::string& path) {
  std::error_code ignored;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ignored);
  return canonical.empty() ? path : canonical.string();
}

void includeInto(toml::table& root, const std::filesystem::path& file, DiagnosticSink& sink,
                 std::vector<std::string>& chain, IncludeBudget& budget) {
  const toml::node* node = root.get("include");
  if (!node) return;
  const std::vector<IncludeName> names = includeNames(*node, sink);
  root.erase("include");
  // The last profile listed is merged first, so that its keys win over earlier ones.
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    if (interruptRequested()) return;  // the loader reports the interruption
    const std::string shown = (file.parent_path() / it->name).lexically_normal().string();
    if (std::find(chain.begin(), chain.end(), shown) != chain.end()) {
      sink.error(it->where, "include", "`" + it->name + "` (" + shown + ") includes itself");
      continue;
    }
    if (chain.size() >= kMaxIncludeDepth) {
      sink.error(it->where, "include", "profiles nest deeper than " + std::to_string(kMaxIncludeDepth) + " files");
      continue;
    }
    if (!budget.read.insert(identity(shown)).second) continue;
    if (budget.read.size() > kMaxIncludedFiles) {
      sink.error(it->where, "include", "more than " + std::to_string(kMaxIncludedFiles) + " profiles in all");
      return;
    }
    std::string text, error;
    if (!readInputFile(shown, text, error)) {
      sink.error(it->where, "include", "cannot include `" + it->name + "`: " + shown + " " + error);
      continue;
    }
    budget.files.push_back(shown);
    budget.bytes += text.size();
    if (budget.bytes > kMaxIncludedBytes) {
      sink.error(it->where, "include", "the profiles come to more than " +
                                           std::to_string(kMaxIncludedBytes >> 20) + " MiB in all");
      return;
    }
    sink.noteInclude(shown, it->where);
    toml::table profile;
    try {
      profile = parseToml(text, shown);
    } catch (const toml::parse_error& parseError) {
      sink.error(parseError.source(), "", "TOML syntax error: " + std::string(parseError.description()));
      continue;
    }
    chain.push_back(shown);
    includeInto(profile, shown, sink, chain, budget);
    chain.pop_back();
    mergeMissing(root, profile);
  }
}

}  // namespace

std::vector<std::string> resolveIncludes(toml::table& root, const std::string& sourceName, DiagnosticSink& sink) {
  std::vector<std::string> chain{std::filesystem::path(sourceName).lexically_normal().string()};
  IncludeBudget budget;
  budget.read.insert(identity(sourceName));
  includeInto(root, sourceName, sink, chain, budget);
  return budget.files;
}

}  // namespace formsim::scenarios
