#include <formsim/engine/scheme_registry.hpp>

#include "schemes/builtin_schemes.hpp"

#include <algorithm>
#include <mutex>

namespace formsim::engine {

namespace {

struct Registry {
  std::mutex mutex;
  // Entries are never removed, so a pointer to one stays valid; a deque-like list keeps
  // them in place as more are added.
  std::vector<std::unique_ptr<SchemeEntry>> entries;
};

Registry& registry() {
  static Registry* const instance = [] {
    auto* r = new Registry;  // never destroyed: schemes may be looked up during exit
    for (SchemeEntry (*make)() : {sorensenRenEntry, leaderFollowerEntry, referenceBroadcastEntry})
      r->entries.push_back(std::make_unique<SchemeEntry>(make()));
    return r;
  }();
  return *instance;
}

}  // namespace

void Scheme::start(const RobotStart& robot, std::span<double> state, FormationState& estimate,
                   std::span<double> estimationMessage, std::span<double> controlMessage) const {
  std::fill(state.begin(), state.end(), 0.0);
  std::fill(estimationMessage.begin(), estimationMessage.end(), 0.0);
  std::fill(controlMessage.begin(), controlMessage.end(), 0.0);
  estimate = wrapState(robot.def->initialEstimate);
}

bool registerScheme(SchemeEntry entry) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  if (entry.name.empty() || !entry.make) return false;
  for (const auto& e : r.entries)
    if (e->name == entry.name) return false;
  r.entries.push_back(std::make_unique<SchemeEntry>(std::move(entry)));
  return true;
}

const SchemeEntry* findScheme(std::string_view name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (const auto& e : r.entries)
    if (e->name == name) return e.get();
  return nullptr;
}

std::vector<std::string> schemeNames() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& e : r.entries) names.push_back(e->name);
  std::sort(names.begin(), names.end());
  return names;
}

SchemeParams withDefaults(const SchemeEntry& entry, const SchemeParams& given) {
  SchemeParams out;
  for (const SchemeParam& p : entry.params) {
    const auto it = given.find(p.name);
    out[p.name] = it == given.end() ? p.defaultValue : it->second;
  }
  return out;
}

}  // namespace formsim::engine
