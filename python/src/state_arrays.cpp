#include "state_arrays.hpp"

#include <formsim/scenarios/run_outputs.hpp>

#include <pybind11/numpy.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace formsim::python {

namespace {

using Column = scenarios::TimeseriesColumn;

// The longest role name, "intelligent": the width of the role array's strings.
constexpr std::size_t kRoleWidth = 11;

const char* kindName(Column::Type type) {
  switch (type) {
    case Column::Type::kNumber: return "number";
    case Column::Type::kInteger: return "integer";
    case Column::Type::kRole: return "role";
  }
  return "number";
}

// A role name as numpy stores unicode: kRoleWidth UCS-4 code units, zero padded. Made
// once per role, and copied.
using RoleText = std::array<char32_t, kRoleWidth>;

RoleText roleText(engine::Role role) {
  RoleText text{};
  const char* name = engine::roleName(role);
  for (std::size_t i = 0; name[i] != '\0' && i < kRoleWidth; ++i) text[i] = static_cast<unsigned char>(name[i]);
  return text;
}

void putRole(char32_t* out, engine::Role role) {
  static const std::array<RoleText, 3> kTexts = {roleText(engine::Role::kLeader),
                                                 roleText(engine::Role::kIntelligent),
                                                 roleText(engine::Role::kSimple)};
  std::memcpy(out, kTexts[static_cast<std::size_t>(role)].data(), sizeof(RoleText));
}

}  // namespace

py::dict stateArrays(const engine::SampleRecord& record) {
  const std::span<const Column> columns = scenarios::timeseriesColumns(record.safetyLayer);
  const auto n = static_cast<py::ssize_t>(record.robots.size());
  std::vector<py::array> arrays;
  // The columns of each type, with where their values go: a loop per type, no switch
  // per value (10,000 robots x 27 columns are 270,000 values).
  std::vector<std::pair<const Column*, double*>> numbers;
  std::vector<std::pair<const Column*, std::int64_t*>> integers;
  std::vector<std::pair<const Column*, char32_t*>> roles;
  for (const Column& c : columns) {
    if (c.type == Column::Type::kNumber) {
      py::array_t<double> a(n);
      numbers.emplace_back(&c, a.mutable_data());
      arrays.push_back(std::move(a));
    } else if (c.type == Column::Type::kInteger) {
      py::array_t<std::int64_t> a(n);
      integers.emplace_back(&c, a.mutable_data());
      arrays.push_back(std::move(a));
    } else {
      py::array a(py::dtype("<U" + std::to_string(kRoleWidth)), std::vector<py::ssize_t>{n});
      roles.emplace_back(&c, static_cast<char32_t*>(a.mutable_data()));
      arrays.push_back(std::move(a));
    }
  }
  // In blocks of robots, column by column: a block's records stay in cache while each
  // column's values are written one after another (27 scattered stores a robot were half
  // the time).
  constexpr py::ssize_t kBlock = 128;
  const engine::RobotRecord* robots = record.robots.data();
  for (py::ssize_t begin = 0; begin < n; begin += kBlock) {
    const py::ssize_t end = std::min(n, begin + kBlock);
    for (const auto& [column, out] : numbers)
      for (py::ssize_t i = begin; i < end; ++i) out[i] = column->value(record, robots[i]);
    for (const auto& [column, out] : integers)
      for (py::ssize_t i = begin; i < end; ++i) out[i] = static_cast<std::int64_t>(column->value(record, robots[i]));
    for (const auto& [column, out] : roles)
      for (py::ssize_t i = begin; i < end; ++i)
        putRole(out + i * kRoleWidth, static_cast<engine::Role>(column->value(record, robots[i])));
  }
  py::dict out;
  for (std::size_t c = 0; c < columns.size(); ++c) out[columns[c].name] = std::move(arrays[c]);
  // A scheme's own columns, after the fixed ones, as in timeseries.csv.
  const std::size_t own = record.schemeColumns.size();
  for (std::size_t c = 0; c < own; ++c) {
    py::array_t<double> a(n);
    double* values = a.mutable_data();
    for (py::ssize_t i = 0; i < n; ++i) values[i] = record.schemeValues[static_cast<std::size_t>(i) * own + c];
    out[py::str(record.schemeColumns[c])] = std::move(a);
  }
  return out;
}

py::list timeseriesColumnKinds(bool safetyLayer) {
  py::list out;
  for (const Column& c : scenarios::timeseriesColumns(safetyLayer)) out.append(py::make_tuple(c.name, kindName(c.type)));
  return out;
}

}  // namespace formsim::python
