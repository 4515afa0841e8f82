#include "communication.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace formsim::engine {

namespace {

// Robot i's in-edges in a link table, [first, last), as indices into its per-edge arrays.
template <typename Table>
std::pair<std::size_t, std::size_t> edgesOf(const Table& table, int robot) {
  return {static_cast<std::size_t>(table.begin[static_cast<std::size_t>(robot)]),
          static_cast<std::size_t>(table.begin[static_cast<std::size_t>(robot) + 1])};
}

// Robot i's inboxes in a link table, const or not as the table is.
template <typename Table>
auto inboxesOf(Table& table, int robot) {
  const auto [first, last] = edgesOf(table, robot);
  return std::span(table.inbox).subspan(first, last - first);
}

}  // namespace

template <typename Message>
CommunicationLayer::LinkTable<Message> CommunicationLayer::makeTable(const Digraph& graph,
                                                                     const std::vector<RobotMessage>& initial) {
  LinkTable<Message> table;
  const int n = graph.nodeCount();
  table.begin.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i < n; ++i) {
    table.begin.push_back(static_cast<int>(table.sender.size()));
    for (const Edge& e : graph.inEdges(i)) {
      table.sender.push_back(e.from);
      // Before sample 0 every robot holds its neighbours' initial estimates, zero rate.
      table.inbox.push_back({Message::of(initial[e.from]), false});
    }
  }
  table.begin.push_back(static_cast<int>(table.sender.size()));
  return table;
}

CommunicationLayer::CommunicationLayer(const Digraph& estimation, const Digraph& control,
                                       std::vector<RobotMessage> initial, int history)
    : estimation_(makeTable<EstimateMessage>(estimation, initial)),
      control_(makeTable<ErrorMessage>(control, initial)),
      initial_(std::move(initial)),
      history_(static_cast<std::size_t>(history), initial_) {
  assert(history >= 1);
}

RobotMessage& CommunicationLayer::outgoing(std::int64_t sample, int robot) {
  RobotMessage& m = history_[static_cast<std::size_t>(sample % static_cast<std::int64_t>(history_.size()))]
                            [static_cast<std::size_t>(robot)];
  m.sentAt = sample;
  return m;
}

void CommunicationLayer::carryPayloads(std::array<int, 2> sizes, std::array<std::vector<double>, 2> initial) {
  const std::size_t robots = initial_.size();
  const std::array<std::size_t, 2> edges{estimation_.sender.size(), control_.sender.size()};
  const std::array<const std::vector<int>*, 2> senders{&estimation_.sender, &control_.sender};
  for (std::size_t g = 0; g < 2; ++g) {
    PayloadChannel& channel = payloads_[g];
    const auto size = static_cast<std::size_t>(sizes[g]);
    channel.size = sizes[g];
    channel.initial = std::move(initial[g]);
    channel.initial.resize(robots * size, 0.0);
    channel.history.assign(history_.size() * robots * size, 0.0);
    for (std::size_t slot = 0; slot < history_.size(); ++slot)
      std::copy(channel.initial.begin(), channel.initial.end(), channel.history.begin() + static_cast<std::ptrdiff_t>(slot * robots * size));
    // Before sample 0 every robot holds its neighbours' initial messages, as for the paper's.
    channel.inbox.assign(edges[g] * size, 0.0);
    for (std::size_t e = 0; e < edges[g]; ++e) {
      const auto from = static_cast<std::size_t>((*senders[g])[e]);
      std::copy_n(channel.initial.begin() + static_cast<std::ptrdiff_t>(from * size), size,
                  channel.inbox.begin() + static_cast<std::ptrdiff_t>(e * size));
    }
  }
}

std::span<double> CommunicationLayer::outgoingPayload(int g, std::int64_t sample, int robot) {
  PayloadChannel& channel = payloads_[static_cast<std::size_t>(g)];
  const auto size = static_cast<std::size_t>(channel.size);
  const auto slot = static_cast<std::size_t>(sample % static_cast<std::int64_t>(history_.size()));
  return std::span(channel.history).subspan((slot * initial_.size() + static_cast<std::size_t>(robot)) * size, size);
}

std::span<const double> CommunicationLayer::sentPayload(const PayloadChannel& channel, int robot,
                                                        std::int64_t stamp) const {
  const auto size = static_cast<std::size_t>(channel.size);
  if (stamp < 0) return std::span(channel.initial).subspan(static_cast<std::size_t>(robot) * size, size);
  const auto slot = static_cast<std::size_t>(stamp % static_cast<std::int64_t>(history_.size()));
  return std::span(channel.history).subspan((slot * initial_.size() + static_cast<std::size_t>(robot)) * size, size);
}

std::span<const double> CommunicationLayer::inboxPayloads(int g, int robot) const {
  const PayloadChannel& channel = payloads_[static_cast<std::size_t>(g)];
  const auto [first, last] = g == 0 ? edgesOf(estimation_, robot) : edgesOf(control_, robot);
  const auto size = static_cast<std::size_t>(channel.size);
  return std::span(channel.inbox).subspan(first * size, (last - first) * size);
}

void CommunicationLayer::growHistory(int history) {
  const auto oldSize = static_cast<std::int64_t>(history_.size());
  if (history <= oldSize) return;
  std::vector<std::vector<RobotMessage>> grown(static_cast<std::size_t>(history), initial_);
  std::array<std::vector<double>, 2> grownPayloads;
  const std::size_t robots = initial_.size();
  for (std::size_t g = 0; g < 2; ++g) {
    const PayloadChannel& channel = payloads_[g];
    grownPayloads[g].resize(static_cast<std::size_t>(history) * robots * static_cast<std::size_t>(channel.size));
    for (std::int64_t slot = 0; slot < history; ++slot)
      std::copy(channel.initial.begin(), channel.initial.end(),
                grownPayloads[g].begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(slot) * channel.initial.size()));
  }
  const std::int64_t oldest = std::max<std::int64_t>(firstKept_, lastSent_ - oldSize + 1);
  for (std::int64_t stamp = std::max<std::int64_t>(oldest, 0); stamp <= lastSent_; ++stamp) {
    grown[static_cast<std::size_t>(stamp % history)] = history_[static_cast<std::size_t>(stamp % oldSize)];
    for (std::size_t g = 0; g < 2; ++g) {
      const std::size_t row = robots * static_cast<std::size_t>(payloads_[g].size);
      std::copy_n(payloads_[g].history.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(stamp % oldSize) * row), row,
                  grownPayloads[g].begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(stamp % history) * row));
    }
  }
  history_ = std::move(grown);
  for (std::size_t g = 0; g < 2; ++g) payloads_[g].history = std::move(grownPayloads[g]);
  firstKept_ = oldest;
}

const RobotMessage& CommunicationLayer::sentMessage(int robot, std::int64_t stamp) const {
  if (stamp < 0) return initial_[robot];
  return history_[static_cast<std::size_t>(stamp % static_cast<std::int64_t>(history_.size()))][robot];
}

template <typename Message>
void CommunicationLayer::deliverTable(std::int64_t sample, LinkTable<Message>& table, std::span<const LinkSeam> links,
                                      const Seams& seams, int receiver, PayloadChannel& payload) {
  const std::int64_t oldestKept =
      std::max(firstKept_, lastSent_ - static_cast<std::int64_t>(history_.size()) + 1);
  const auto [first, last] = edgesOf(table, receiver);
  for (std::size_t e = first; e < last; ++e) {
    InboxOf<Message>& inbox = table.inbox[e];
    inbox.fresh = false;
    const LinkSeam& link = links[e];
    const int sender = table.sender[e];
    const RobotSeam& from = seams.robots[sender];
    if (!link.up || link.lostNow || !from.sends || !from.present) continue;
    // A message sent after sample k-1 arrives at sample k, delaySamples later with a delay.
    const std::int64_t stamp = sample - 1 - link.delaySamples;
    if (stamp >= 0 && stamp < oldestKept) continue;  // older than the history holds
    const RobotMessage& message = sentMessage(sender, stamp < 0 ? -1 : stamp);
    // Messages are not reordered: one older than what the link already gave is dropped,
    // unless the fault allows reordering.
    if (message.sentAt <= inbox.message.sentAt && !link.reorder && sample > 0) continue;
    inbox.message = Message::of(message);
    inbox.fresh = true;
    if (payload.size > 0) {
      const std::span<const double> sent = sentPayload(payload, sender, stamp < 0 ? -1 : stamp);
      std::copy(sent.begin(), sent.end(), payload.inbox.begin() + static_cast<std::ptrdiff_t>(e * static_cast<std::size_t>(payload.size)));
    }
  }
}

void CommunicationLayer::deliver(std::int64_t sample, const Seams& seams) {
  for (int robot = 0; robot + 1 < static_cast<int>(estimation_.begin.size()); ++robot) deliverTo(robot, sample, seams);
}

void CommunicationLayer::deliverTo(int receiver, std::int64_t sample, const Seams& seams) {
  deliverTable(sample, estimation_, seams.estimationLinks, seams, receiver, payloads_[0]);
  deliverTable(sample, control_, seams.controlLinks, seams, receiver, payloads_[1]);
}

std::span<const EstimationInbox> CommunicationLayer::estimationInboxes(int robot) const {
  return inboxesOf(estimation_, robot);
}

std::span<const ControlInbox> CommunicationLayer::controlInboxes(int robot) const { return inboxesOf(control_, robot); }

std::span<EstimationInbox> CommunicationLayer::arrivingEstimationInboxes(int robot) {
  return inboxesOf(estimation_, robot);
}

std::span<ControlInbox> CommunicationLayer::arrivingControlInboxes(int robot) { return inboxesOf(control_, robot); }

}  // namespace formsim::engine
