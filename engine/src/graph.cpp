#include <formsim/engine/graph.hpp>
#include <formsim/engine/spectrum.hpp>

#include <algorithm>
#include <cassert>

namespace formsim::engine {

Digraph::Digraph(int nodeCount) : inEdges_(static_cast<std::size_t>(nodeCount)) {}

void Digraph::addEdge(int from, int to, double weight) {
  assert(from >= 0 && from < nodeCount() && to >= 0 && to < nodeCount());
  if (from == to) return;
  auto& in = inEdges_[to];
  // Keep each in-list sorted by sender, so consensus sums run in a fixed order.
  auto it = std::lower_bound(in.begin(), in.end(), from,
                             [](const Edge& e, int sender) { return e.from < sender; });
  if (it != in.end() && it->from == from) {
    it->weight = weight;
  } else {
    in.insert(it, Edge{from, to, weight});
  }
}

bool Digraph::removeEdge(int from, int to) {
  auto& in = inEdges_[to];
  auto it = std::find_if(in.begin(), in.end(), [from](const Edge& e) { return e.from == from; });
  if (it == in.end()) return false;
  in.erase(it);
  return true;
}

bool Digraph::hasEdge(int from, int to) const {
  const auto& in = inEdges_[to];
  return std::any_of(in.begin(), in.end(), [from](const Edge& e) { return e.from == from; });
}

std::vector<Edge> Digraph::edges() const {
  std::vector<Edge> all;
  all.reserve(edgeCount());
  for (const auto& in : inEdges_) all.insert(all.end(), in.begin(), in.end());
  return all;
}

std::size_t Digraph::edgeCount() const {
  std::size_t count = 0;
  for (const auto& in : inEdges_) count += in.size();
  return count;
}

LeaderReachability checkLeaderSpanningTree(const Digraph& graph, std::span<const char> isLeader,
                                           std::span<const char> isActive) {
  const int n = graph.nodeCount();
  assert(static_cast<int>(isLeader.size()) == n && static_cast<int>(isActive.size()) == n);

  // Out-lists of the active subgraph, for a search from the virtual root.
  std::vector<std::vector<int>> out(static_cast<std::size_t>(n));
  for (int to = 0; to < n; ++to) {
    if (!isActive[to]) continue;
    for (const Edge& e : graph.inEdges(to)) {
      if (isActive[e.from]) out[e.from].push_back(to);
    }
  }
  // The virtual root's children are the active leaders.
  std::vector<char> reached(static_cast<std::size_t>(n), 0);
  std::vector<int> frontier;
  for (int i = 0; i < n; ++i) {
    if (isActive[i] && isLeader[i]) {
      reached[i] = 1;
      frontier.push_back(i);
    }
  }
  while (!frontier.empty()) {
    const int node = frontier.back();
    frontier.pop_back();
    for (int next : out[node]) {
      if (!reached[next]) {
        reached[next] = 1;
        frontier.push_back(next);
      }
    }
  }
  LeaderReachability result;
  for (int i = 0; i < n; ++i) {
    if (isActive[i] && !reached[i]) result.cutOff.push_back(i);
  }
  result.spanningTree = result.cutOff.empty();
  return result;
}

Eigen::MatrixXd laplacian(const Digraph& graph) {
  const int n = graph.nodeCount();
  Eigen::MatrixXd l = Eigen::MatrixXd::Zero(n, n);
  for (int to = 0; to < n; ++to) {
    for (const Edge& e : graph.inEdges(to)) {
      l(to, e.from) -= e.weight;
      l(to, to) += e.weight;
    }
  }
  return l;
}

std::vector<std::complex<double>> laplacianSpectrum(const Digraph& graph) {
  if (graph.nodeCount() == 0) return {};
  const Eigen::VectorXcd spectrum = eigenvalues(laplacian(graph));
  std::vector<std::complex<double>> values(spectrum.begin(), spectrum.end());
  std::sort(values.begin(), values.end(), [](const auto& a, const auto& b) {
    if (a.real() != b.real()) return a.real() < b.real();
    return a.imag() < b.imag();
  });
  return values;
}

}  // namespace formsim::engine
