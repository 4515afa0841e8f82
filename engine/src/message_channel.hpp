#pragma once
// Messages in continuous time (docs/spec.md, section 7.2). Each message a robot sends goes
// down each of its out-links with a latency and a loss drawn for that message on that
// link; it is delivered at its arrival time and used at the receiver's next sample, where
// the newest arrived message of each link wins (newest by the sender's sample count, not by
// arrival). A message older than one the link has already delivered arrived out of order
// and is dropped, unless a fault allows reordering (LinkSeam::reorder), as in lock-step.

#include "communication.hpp"
#include "flight_queue.hpp"

#include <formsim/engine/execution_def.hpp>
#include <formsim/engine/graph.hpp>
#include <formsim/engine/random.hpp>
#include <formsim/engine/seams.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace formsim::engine {

class MessageChannels {
 public:
  MessageChannels() = default;
  /// One channel per edge of each graph, each with its own stream for loss and latency,
  /// split off `seed` by (graph, sender, receiver), so that a link's draws do not depend on
  /// which other links exist. `period` is T, for the whole-sample delays of comm_delay faults.
  MessageChannels(const Digraph& estimation, const Digraph& control, const MessageDef& def,
                  double period, std::uint64_t seed);
  /// Before sample 0 every robot holds its neighbours' `initial` messages (their initial
  /// estimates, zero rate), as in lock-step: each link delivers its sender's at the
  /// receiver's first sample unless a message sent since has arrived.
  /// A sender that is not present at the start (it joins later) is not heard.
  void holdInitial(std::span<const RobotMessage> initial, const Seams& seams);

  /// Robot `sender` sends `message` at true time `t` (its sample count in message.sentAt).
  /// A link that is down or lost now, or a sender that is silent or absent, sends nothing.
  void send(int sender, double t, const RobotMessage& message, const Seams& seams);
  /// At robot `receiver`'s sample at true time `t`: every message that arrived strictly
  /// before t leaves its link, and the newest of each link fills the link's inbox (fresh).
  /// A link that is down at delivery loses what arrived on it.
  void deliver(int receiver, double t, CommunicationLayer& inboxes, const Seams& seams);

  /// Asks the processor to start loading robot `receiver`'s in-links, whose delivery comes
  /// soon: samples run in time order, so their links are scattered in memory.
  void prefetchFor(int receiver) const;

  /// Messages sent but not yet delivered, over all links.
  std::size_t inFlight() const;

 private:
  struct InFlight {
    double arrival = 0.0;  // s, true time
    RobotMessage message;
  };
  struct Link {
    FlightQueue<InFlight, 2> queue;  // in send order; short (about latency / T messages)
    bool delivered = false;          // false until the link has delivered its first message
  };
  struct Graph {
    std::vector<Link> links;         // in Digraph::edges() order
    std::vector<Random> random;      // per link, apart: only sending reads them
    std::vector<int> outLinks;       // every sender's links, sender by sender
    std::vector<int> firstOutLink;   // per sender, where its links start; then the end
    std::vector<int> firstInLink;    // per receiver, then one past the end
    std::span<const int> outLinksOf(int sender) const {
      const auto first = static_cast<std::size_t>(firstOutLink[static_cast<std::size_t>(sender)]);
      return std::span<const int>(outLinks).subspan(
          first, static_cast<std::size_t>(firstOutLink[static_cast<std::size_t>(sender) + 1]) - first);
    }
  };
  static Graph makeGraph(const Digraph& graph, int kind, std::uint64_t seed);
  void sendOn(Graph& graph, std::span<const LinkSeam> seams, int sender, double t, const RobotMessage& message);
  template <typename Message>
  static void deliverOn(Graph& graph, std::span<const LinkSeam> seams, int receiver, double t,
                        std::span<InboxOf<Message>> inboxes);

  MessageDef def_;
  double period_ = 0.05;
  Graph estimation_;
  Graph control_;
};

}  // namespace formsim::engine
