#pragma once
// Simulation.graphs() and Simulation.messages(): the graphs in effect now, after faults,
// and what each robot holds from its neighbours, as numpy arrays (docs/python.md).
#include <formsim/engine/simulation.hpp>

#include <pybind11/pybind11.h>

namespace formsim::python {

namespace py = pybind11;

/// {"estimation": {...}, "control": {...}, "spanning_tree": bool, "cut_off": ids,
///  "spectral_radius": float or None}; each graph {"edges": (m, 2) int64 robot ids
/// (from, to), "weights": (m,), "adjacency": (n, n), a_ij = weight of j -> i}.
py::dict graphArrays(const engine::Simulation& sim);

/// {"estimation": {...}, "control": {...}}, one entry per in-edge of the scenario's graph,
/// receivers in robot order: "receiver", "sender" (ids), "sent_at" (the sample it was
/// sent after, -1 the initial message), "fresh" (delivered at the last sample), and
/// "payload" (edges x message size float64).
py::dict messageArrays(const engine::Simulation& sim);

}  // namespace formsim::python
