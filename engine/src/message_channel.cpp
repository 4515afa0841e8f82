#include "message_channel.hpp"

#include <formsim/engine/physical_limits.hpp>

#include <algorithm>
#include <cassert>

namespace formsim::engine {

MessageChannels::Graph MessageChannels::makeGraph(const Digraph& graph, int kind, std::uint64_t seed) {
  Graph g;
  const int n = graph.nodeCount();
  std::vector<std::vector<int>> outLinks(static_cast<std::size_t>(n));
  g.firstInLink.reserve(static_cast<std::size_t>(n) + 1);
  const auto count = static_cast<std::uint64_t>(n);
  for (int to = 0; to < n; ++to) {
    g.firstInLink.push_back(static_cast<int>(g.links.size()));
    for (const Edge& e : graph.inEdges(to)) {
      const std::uint64_t index = (static_cast<std::uint64_t>(kind) * count + static_cast<std::uint64_t>(e.from)) * count +
                                  static_cast<std::uint64_t>(to);
      outLinks[e.from].push_back(static_cast<int>(g.links.size()));
      g.links.emplace_back();
      g.random.push_back(Random::stream(seed, StreamPurpose::kMessageDelivery, index));
    }
  }
  g.firstInLink.push_back(static_cast<int>(g.links.size()));
  // Every sender's links in one array (in the order above), so a send reads one run of it.
  for (const std::vector<int>& links : outLinks) {
    g.firstOutLink.push_back(static_cast<int>(g.outLinks.size()));
    g.outLinks.insert(g.outLinks.end(), links.begin(), links.end());
  }
  g.firstOutLink.push_back(static_cast<int>(g.outLinks.size()));
  return g;
}

MessageChannels::MessageChannels(const Digraph& estimation, const Digraph& control, const MessageDef& def,
                                 double period, std::uint64_t seed)
    : def_(def), period_(period), estimation_(makeGraph(estimation, 0, seed)), control_(makeGraph(control, 1, seed)) {}

void MessageChannels::holdInitial(std::span<const RobotMessage> initial, const Seams& seams) {
  for (Graph* g : {&estimation_, &control_}) {
    for (std::size_t from = 0; from + 1 < g->firstOutLink.size(); ++from) {
      if (!seams.robots[from].present) continue;
      for (const int e : g->outLinksOf(static_cast<int>(from))) g->links[e].queue.push_front(InFlight{-1.0, initial[from]});
    }
  }
}

void MessageChannels::sendOn(Graph& graph, std::span<const LinkSeam> seams, int sender, double t,
                             const RobotMessage& message) {
  for (const int e : graph.outLinksOf(sender)) {
    const LinkSeam& seam = seams[e];
    if (!seam.up || seam.lostNow) continue;
    Random& random = graph.random[e];
    // Both draws are taken whatever the outcome, so a link's stream advances one message
    // at a time and a change of the loss rate does not shift its latencies.
    const bool lost = def_.loss > 0.0 && random.bernoulli(def_.loss);
    const double latency =
        def_.latency.alwaysZero() ? 0.0 : std::clamp(draw(def_.latency, random), 0.0, limits::kMessageLatency.max);
    if (lost) continue;
    graph.links[e].queue.push_back({t + latency + seam.delaySamples * period_, message});
  }
}

void MessageChannels::send(int sender, double t, const RobotMessage& message, const Seams& seams) {
  const RobotSeam& from = seams.robots[sender];
  if (!from.sends || !from.present) return;
  sendOn(estimation_, seams.estimationLinks, sender, t, message);
  sendOn(control_, seams.controlLinks, sender, t, message);
}

template <typename Message>
void MessageChannels::deliverOn(Graph& graph, std::span<const LinkSeam> seams, int receiver, double t,
                                std::span<InboxOf<Message>> inboxes) {
  const int first = graph.firstInLink[receiver];
  assert(static_cast<int>(inboxes.size()) == graph.firstInLink[receiver + 1] - first);
  for (std::size_t k = 0; k < inboxes.size(); ++k) {
    const int e = first + static_cast<int>(k);
    InboxOf<Message>& inbox = inboxes[k];
    inbox.fresh = false;
    Link& link = graph.links[e];
    auto& queue = link.queue;
    // The newest message that has arrived (strictly before t, so that a message sent at
    // the same instant as the receiver samples is used at its next sample, as in lock-step).
    const InFlight* newest = nullptr;
    std::size_t arrived = 0;
    for (const InFlight& m : queue) {
      if (!(m.arrival < t)) continue;
      ++arrived;
      if (!newest || m.message.sentAt > newest->message.sentAt) newest = &m;
    }
    if (!newest) continue;
    if (seams[e].up && (!link.delivered || newest->message.sentAt > inbox.message.sentAt || seams[e].reorder)) {
      inbox.message = Message::of(newest->message);
      inbox.fresh = true;
      link.delivered = true;
    }
    if (arrived == queue.size()) {
      queue.clear();
    } else {
      queue.eraseIf([t](const InFlight& m) { return m.arrival < t; });
    }
  }
}

void MessageChannels::deliver(int receiver, double t, CommunicationLayer& inboxes, const Seams& seams) {
  deliverOn(estimation_, seams.estimationLinks, receiver, t, inboxes.arrivingEstimationInboxes(receiver));
  deliverOn(control_, seams.controlLinks, receiver, t, inboxes.arrivingControlInboxes(receiver));
}

void MessageChannels::prefetchFor(int receiver) const {
  for (const Graph* g : {&estimation_, &control_}) {
    const auto r = static_cast<std::size_t>(receiver);
    if (r + 1 >= g->firstInLink.size()) continue;
    for (int e = g->firstInLink[r]; e < g->firstInLink[r + 1]; ++e) __builtin_prefetch(&g->links[static_cast<std::size_t>(e)]);
  }
}

std::size_t MessageChannels::inFlight() const {
  std::size_t total = 0;
  for (const Graph* g : {&estimation_, &control_})
    for (const Link& link : g->links) total += link.queue.size();
  return total;
}

}  // namespace formsim::engine
