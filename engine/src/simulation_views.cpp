// The views of a running simulation that do not step it: the effective graphs with the
// seams applied, the spanning-tree verdict (and the topology event when it changes), and
// the snapshot the renderer draws.
#include <formsim/engine/estimator_stability.hpp>

#include "simulation_state.hpp"

#include <box2d/box2d.h>

namespace formsim::engine {

void Simulation::State::refreshTopology() {
  if (!seams.topologyChanged) return;
  seams.topologyChanged = false;
  const int n = static_cast<int>(robots.size());
  for (int i = 0; i < n; ++i) {
    const bool present = seams.robots[i].present;
    if (bodies[i]->IsEnabled() != present) bodies[i]->SetEnabled(present);
  }
  std::vector<char> isLeader(static_cast<std::size_t>(n)), isActive(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    isLeader[i] = robots[i].role == Role::kLeader;
    isActive[i] = inTeam(i);
  }
  Digraph usable(n);
  int estimationEdges = 0;
  const auto edges = def.estimationGraph.edges();
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Edge& edge = edges[e];
    if (seams.estimationLinks[e].up && seams.robots[edge.from].sends && isActive[edge.from] && isActive[edge.to]) {
      usable.addEdge(edge.from, edge.to);
      ++estimationEdges;
    }
  }
  int controlEdges = 0;
  const auto controlList = def.controlGraph.edges();
  for (std::size_t e = 0; e < controlList.size(); ++e) {
    if (seams.controlLinks[e].up && seams.robots[controlList[e].from].sends && isActive[controlList[e].from] &&
        isActive[controlList[e].to])
      ++controlEdges;
  }
  reachability = checkLeaderSpanningTree(usable, isLeader, isActive);
  SimEvent event;
  event.sample = sample;
  event.t = static_cast<double>(sample) * period();
  event.kind = EventKind::kTopology;
  event.spanningTree = reachability.spanningTree;
  for (int i : reachability.cutOff) event.robotIds.push_back(def.robots[i].id);
  for (int i = 0; i < n; ++i)
    if (isLeader[i] && isActive[i]) event.leaderIds.push_back(def.robots[i].id);
  event.estimationEdges = estimationEdges;
  event.controlEdges = controlEdges;
  std::vector<Role> roles(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) roles[i] = robots[i].role;
  event.estimatorSpectralRadius =
      engine::estimatorSpectralRadius(usable, roles, isActive, def.gamma, period(), def.isolated).value_or(-1.0);
  events.push_back(std::move(event));
}

Digraph Simulation::effectiveEstimationGraph() const {
  const State& s = *state_;
  Digraph g(static_cast<int>(s.robots.size()));
  const auto edges = s.def.estimationGraph.edges();
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (s.seams.estimationLinks[e].up && s.seams.robots[edges[e].from].sends && s.inTeam(edges[e].from) &&
        s.inTeam(edges[e].to))
      g.addEdge(edges[e].from, edges[e].to, edges[e].weight);
  }
  return g;
}

Digraph Simulation::effectiveControlGraph() const {
  const State& s = *state_;
  Digraph g(static_cast<int>(s.robots.size()));
  const auto edges = s.def.controlGraph.edges();
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (s.seams.controlLinks[e].up && s.seams.robots[edges[e].from].sends && s.inTeam(edges[e].from) &&
        s.inTeam(edges[e].to))
      g.addEdge(edges[e].from, edges[e].to, edges[e].weight);
  }
  return g;
}

std::optional<double> Simulation::estimatorSpectralRadius() const {
  const State& s = *state_;
  const int n = static_cast<int>(s.robots.size());
  std::vector<Role> roles(static_cast<std::size_t>(n));
  std::vector<char> isActive(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    roles[i] = s.robots[i].role;
    isActive[i] = s.inTeam(i);
  }
  return engine::estimatorSpectralRadius(effectiveEstimationGraph(), roles, isActive, s.def.gamma, s.period(),
                                         s.def.isolated);
}

std::vector<HeldMessage> Simulation::heldMessages(int robot, SchemeGraph g) const {
  const State& s = *state_;
  const Digraph& graph = g == SchemeGraph::kEstimation ? s.def.estimationGraph : s.def.controlGraph;
  const auto in = graph.inEdges(robot);
  const int gi = static_cast<int>(g);
  const auto size = static_cast<std::size_t>(s.communication.payloadSize(gi));
  const std::span<const double> payloads = s.communication.inboxPayloads(gi, robot);
  std::vector<HeldMessage> out;
  for (std::size_t e = 0; e < in.size(); ++e) {
    HeldMessage m;
    m.sender = in[e].from;
    m.weight = in[e].weight;
    if (g == SchemeGraph::kEstimation) {
      const EstimationInbox& inbox = s.communication.estimationInboxes(robot)[e];
      m.sentAt = inbox.message.sentAt;
      m.fresh = inbox.fresh;
      if (!s.scheme) m.payload = {inbox.message.xi.x(), inbox.message.xi.y(), inbox.message.xi.z(),
                                  inbox.message.xidot.x(), inbox.message.xidot.y(), inbox.message.xidot.z()};
    } else {
      const ControlInbox& inbox = s.communication.controlInboxes(robot)[e];
      m.sentAt = inbox.message.sentAt;
      m.fresh = inbox.fresh;
      if (!s.scheme) m.payload = {inbox.message.trackingError.x(), inbox.message.trackingError.y()};
    }
    if (s.scheme) m.payload.assign(payloads.begin() + static_cast<std::ptrdiff_t>(e * size),
                                   payloads.begin() + static_cast<std::ptrdiff_t>((e + 1) * size));
    out.push_back(std::move(m));
  }
  return out;
}

LeaderReachability Simulation::leaderReachability() const {
  const State& s = *state_;
  const int n = static_cast<int>(s.robots.size());
  std::vector<char> isLeader(static_cast<std::size_t>(n)), isActive(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    isLeader[i] = s.robots[i].role == Role::kLeader;
    isActive[i] = s.inTeam(i);
  }
  return checkLeaderSpanningTree(effectiveEstimationGraph(), isLeader, isActive);
}

void Simulation::fillSnapshot(WorldSnapshot& snapshot) const {
  const State& s = *state_;
  snapshot.t = s.record.t;
  snapshot.duration = s.def.duration;
  snapshot.reference = s.record.reference;
  snapshot.world = s.def.world;
  snapshot.team = s.record.team;
  snapshot.robots.resize(s.robots.size());
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotDef& d = s.def.robots[i];
    const RobotRecord& rec = s.record.robots[i];
    SnapshotRobot& out = snapshot.robots[i];
    out.id = d.id;
    out.role = s.robots[i].role;
    out.alive = rec.alive;
    out.present = s.seams.robots[i].present;
    out.isolated = rec.isolated;
    out.newLeader = s.robots[i].becameLeader;
    out.pose = rec.pose;
    out.length = d.type.length;
    out.width = d.type.width;
    out.wheelDiameter = d.type.wheelDiameter;
    out.wheelBase = d.type.wheelBase;
    out.axleOffset = d.type.axleOffset;
    out.handPoint = rec.handPoint;
    out.desiredPoint = rec.desiredPoint;
    out.estimate = rec.estimate;
    out.offset = d.offset;
    out.wheelSlip = rec.wheelSlip;
    out.lastContact = s.contacts.lastStart(static_cast<int>(i));
    out.safetyRadius = s.safety ? s.safety->radius(static_cast<int>(i)) : 0.0;
  }
  snapshot.obstacleLastContact = s.contacts.obstacleLastStarts();
  snapshot.wallLastContact = s.contacts.wallLastStarts();
  snapshot.edges.clear();
  auto addEdges = [&](const Digraph& graph, const std::vector<LinkSeam>& links, GraphKind kind) {
    const auto edges = graph.edges();
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const LinkSeam& link = links[e];
      LinkStatus status = LinkStatus::kUp;
      if (!link.up || !s.seams.robots[edges[e].from].sends || !s.inTeam(edges[e].from)) {
        status = LinkStatus::kDown;
      } else if (link.lostNow) {
        status = LinkStatus::kLost;
      } else if (link.delaySamples > 0) {
        status = LinkStatus::kDelayed;
      }
      snapshot.edges.push_back({edges[e].from, edges[e].to, kind, status});
    }
  };
  addEdges(s.def.estimationGraph, s.seams.estimationLinks, GraphKind::kEstimation);
  addEdges(s.def.controlGraph, s.seams.controlLinks, GraphKind::kControl);
}

}  // namespace formsim::engine
