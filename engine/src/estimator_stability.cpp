#include <formsim/engine/estimator_stability.hpp>
#include <formsim/engine/spectrum.hpp>

#include <algorithm>

namespace formsim::engine {

std::optional<double> estimatorSpectralRadius(const Digraph& graph, std::span<const Role> roles, double gamma,
                                              double period, IsolatedPolicy isolated) {
  const std::vector<char> all(static_cast<std::size_t>(graph.nodeCount()), 1);
  return estimatorSpectralRadius(graph, roles, all, gamma, period, isolated);
}

std::optional<double> estimatorSpectralRadius(const Digraph& full, std::span<const Role> fullRoles,
                                              std::span<const char> active, double gamma, double period,
                                              IsolatedPolicy isolated) {
  // Renumber the active robots 0..n-1 and keep only the links between them.
  std::vector<int> index(static_cast<std::size_t>(full.nodeCount()), -1);
  std::vector<Role> roles;
  for (int i = 0; i < full.nodeCount(); ++i) {
    if (!active[i]) continue;
    index[i] = static_cast<int>(roles.size());
    roles.push_back(fullRoles[i]);
  }
  const int n = static_cast<int>(roles.size());
  if (n > kMaxStabilityCheckRobots) return std::nullopt;
  if (n == 0) return 0.0;
  Digraph graph(n);
  for (const Edge& e : full.edges())
    if (index[e.from] >= 0 && index[e.to] >= 0) graph.addEdge(index[e.from], index[e.to], e.weight);
  // Row i of Mr and Mx: the weights eq. 3 gives to neighbours' rates and to the estimates.
  Eigen::MatrixXd mr = Eigen::MatrixXd::Zero(n, n), mx = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    std::vector<int> used;
    const bool hearsLeader = std::any_of(graph.inEdges(i).begin(), graph.inEdges(i).end(),
                                         [&](const Edge& e) { return roles[e.from] == Role::kLeader; });
    for (const Edge& e : graph.inEdges(i)) {
      if (roles[i] == Role::kIntelligent && hearsLeader && roles[e.from] != Role::kLeader) continue;
      used.push_back(e.from);
    }
    if (roles[i] != Role::kLeader && used.empty()) {
      // Isolated: dead reckoning keeps the own rate; hold zeroes it.
      if (isolated == IsolatedPolicy::kDeadReckon) mr(i, i) = 1.0;
      continue;
    }
    const double divisor = static_cast<double>(used.size()) + (roles[i] == Role::kLeader ? 1.0 : 0.0);
    if (roles[i] == Role::kLeader) mx(i, i) -= gamma / divisor;  // the anchor to xi_d (= 0 here)
    for (int j : used) {
      mr(i, j) += 1.0 / divisor;
      mx(i, i) -= gamma / divisor;
      mx(i, j) += gamma / divisor;
    }
  }
  Eigen::MatrixXd a(2 * n, 2 * n);
  a.topLeftCorner(n, n) = Eigen::MatrixXd::Identity(n, n) + period * mx;
  a.topRightCorner(n, n) = period * mr;
  a.bottomLeftCorner(n, n) = mx;
  a.bottomRightCorner(n, n) = mr;
  return eigenvalues(a).cwiseAbs().maxCoeff();
}

}  // namespace formsim::engine
