#include "team_views.hpp"

#include <pybind11/numpy.h>

#include <vector>

namespace formsim::python {

namespace {

py::dict graphDict(const engine::Digraph& graph, const engine::SimulationDef& def) {
  const auto edges = graph.edges();
  const auto m = static_cast<py::ssize_t>(edges.size());
  const auto n = static_cast<py::ssize_t>(graph.nodeCount());
  py::array_t<std::int64_t> pairs({m, py::ssize_t{2}});
  py::array_t<double> weights(m);
  py::array_t<double> adjacency({n, n});
  auto p = pairs.mutable_unchecked<2>();
  auto w = weights.mutable_unchecked<1>();
  auto a = adjacency.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (py::ssize_t j = 0; j < n; ++j) a(i, j) = 0.0;
  for (py::ssize_t e = 0; e < m; ++e) {
    const engine::Edge& edge = edges[static_cast<std::size_t>(e)];
    p(e, 0) = def.robots[static_cast<std::size_t>(edge.from)].id;
    p(e, 1) = def.robots[static_cast<std::size_t>(edge.to)].id;
    w(e) = edge.weight;
    a(edge.to, edge.from) = edge.weight;
  }
  py::dict out;
  out["edges"] = pairs;
  out["weights"] = weights;
  out["adjacency"] = adjacency;
  return out;
}

py::dict messagesOn(const engine::Simulation& sim, engine::SchemeGraph g) {
  const engine::SimulationDef& def = sim.def();
  std::vector<std::int64_t> receiver, sender, sentAt;
  std::vector<bool> fresh;
  std::vector<double> payload;
  std::size_t size = 0;
  for (int i = 0; i < static_cast<int>(def.robots.size()); ++i) {
    for (const engine::HeldMessage& m : sim.heldMessages(i, g)) {
      receiver.push_back(def.robots[static_cast<std::size_t>(i)].id);
      sender.push_back(def.robots[static_cast<std::size_t>(m.sender)].id);
      sentAt.push_back(m.sentAt);
      fresh.push_back(m.fresh);
      size = m.payload.size();
      payload.insert(payload.end(), m.payload.begin(), m.payload.end());
    }
  }
  const auto count = static_cast<py::ssize_t>(receiver.size());
  py::array_t<bool> freshArray(count);
  for (py::ssize_t e = 0; e < count; ++e) freshArray.mutable_data()[e] = fresh[static_cast<std::size_t>(e)];
  py::array_t<double> payloadArray({count, static_cast<py::ssize_t>(size)});
  std::copy(payload.begin(), payload.end(), payloadArray.mutable_data());
  py::dict out;
  out["receiver"] = py::array_t<std::int64_t>(count, receiver.data());
  out["sender"] = py::array_t<std::int64_t>(count, sender.data());
  out["sent_at"] = py::array_t<std::int64_t>(count, sentAt.data());
  out["fresh"] = freshArray;
  out["payload"] = payloadArray;
  return out;
}

}  // namespace

py::dict graphArrays(const engine::Simulation& sim) {
  const engine::SimulationDef& def = sim.def();
  py::dict out;
  out["estimation"] = graphDict(sim.effectiveEstimationGraph(), def);
  out["control"] = graphDict(sim.effectiveControlGraph(), def);
  const engine::LeaderReachability reach = sim.leaderReachability();
  out["spanning_tree"] = reach.spanningTree;
  py::list cutOff;
  for (int i : reach.cutOff) cutOff.append(def.robots[static_cast<std::size_t>(i)].id);
  out["cut_off"] = cutOff;
  const std::optional<double> radius = sim.estimatorSpectralRadius();
  out["spectral_radius"] = radius ? py::object(py::float_(*radius)) : py::object(py::none());
  return out;
}

py::dict messageArrays(const engine::Simulation& sim) {
  py::dict out;
  out["estimation"] = messagesOn(sim, engine::SchemeGraph::kEstimation);
  out["control"] = messagesOn(sim, engine::SchemeGraph::kControl);
  return out;
}

}  // namespace formsim::python
