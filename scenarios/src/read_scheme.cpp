#include "section_readers.hpp"

#include <formsim/engine/scheme_registry.hpp>

namespace formsim::scenarios {

void readScheme(TableReader& control, engine::SimulationDef& out) {
  const std::vector<std::string> names = engine::schemeNames();
  std::string name(engine::kDefaultScheme);
  if (const toml::node* node = control.get("scheme")) {
    const std::optional<std::string> chosen = readChoiceName(*node, control.pathOf("scheme"), control.sink(), names);
    if (!chosen) return;
    name = *chosen;
  }
  const engine::SchemeEntry* entry = engine::findScheme(name);
  if (!entry) return;  // unregistered between the two calls: the choice above said so
  // Only the keys the scheme declares, each within its range; anything else is unknown.
  TableReader params(control.table("params"), control.pathOf("params"), control.sink());
  engine::SchemeParams given;
  for (const engine::SchemeParam& p : entry->params) {
    double value = p.defaultValue;
    if (params.number(p.name, value, Bounds{.atLeast = p.min, .atMost = p.max})) given[p.name] = value;
  }
  params.finish();
  out.schemeName = name;
  out.scheme = entry->make(engine::withDefaults(*entry, given));
}

}  // namespace formsim::scenarios
