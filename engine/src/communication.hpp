#pragma once
// The communication layer: the messages robots send, kept for a short history for
// delayed delivery (the newest row is the robots' outboxes), and each link's inbox.
// Delivery happens once per controller sample, link by link, as the seams allow; the
// estimator and the controller only read inboxes.

#include <formsim/engine/formation_state.hpp>
#include <formsim/engine/graph.hpp>
#include <formsim/engine/seams.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace formsim::engine {

/// What robot j sends at the end of sample k-1: (xi_j[k], xidot_j[k-1], e_j[k-1]).
struct RobotMessage {
  FormationState xi = FormationState::Zero();
  FormationState xidot = FormationState::Zero();
  Vec2 trackingError{0.0, 0.0};
  std::int64_t sentAt = -1;  ///< sample k-1 it was sent after; -1: the initial message
};

/// What an estimation link delivers of a message: eq. 3 reads the sender's xi and xidot.
struct EstimateMessage {
  FormationState xi = FormationState::Zero();
  FormationState xidot = FormationState::Zero();
  std::int64_t sentAt = -1;
  static EstimateMessage of(const RobotMessage& m) { return {m.xi, m.xidot, m.sentAt}; }
};

/// What a control link delivers of a message: eq. 4 reads the sender's tracking error.
struct ErrorMessage {
  Vec2 trackingError{0.0, 0.0};
  std::int64_t sentAt = -1;
  static ErrorMessage of(const RobotMessage& m) { return {m.trackingError, m.sentAt}; }
};

/// The last message a link delivered, and whether it arrived at this sample. Each graph's
/// inboxes keep only the part of a message its receivers read (64 and 48 bytes, not 80
/// each): every inbox is written each sample, and in a large team with many links they are
/// a large part of the memory a sample passes through.
template <typename Message>
struct InboxOf {
  Message message;
  bool fresh = false;
};
using EstimationInbox = InboxOf<EstimateMessage>;
using ControlInbox = InboxOf<ErrorMessage>;

/// A scheme's messages on one graph (scheme.hpp): `size` doubles each, kept beside the
/// stamps of the history and copied into a link's inbox when the link delivers. Empty for
/// the paper's scheme, whose messages are the RobotMessage fields.
struct PayloadChannel {
  int size = 0;
  std::vector<double> initial;  // [robot * size]
  std::vector<double> history;  // [(stamp % history) * robots + robot) * size]
  std::vector<double> inbox;    // [edge * size], in the link table's edge order
};

class CommunicationLayer {
 public:
  CommunicationLayer() = default;
  /// `initial` is each robot's message before sample 0 (its initial estimate, zero rate).
  CommunicationLayer(const Digraph& estimation, const Digraph& control,
                     std::vector<RobotMessage> initial, int history);

  /// Where robot `robot`'s message sent at the end of `sample` is kept, stamped, for the
  /// robot to fill in place (robots fill their own, from any thread, so a message is
  /// written once, by the thread that worked it out); sent(sample) once all have.
  RobotMessage& outgoing(std::int64_t sample, int robot);
  void sent(std::int64_t sample) { lastSent_ = sample; }
  /// Delivers, on every link, the message its delay selects, at the start of `sample`.
  /// A link delivers nothing while it is down or lost, or while its sender is silent.
  void deliver(std::int64_t sample, const Seams& seams);
  /// deliver() for robot `receiver`'s in-links only: robots' deliveries touch nothing in
  /// common, so they may run on different threads.
  void deliverTo(int receiver, std::int64_t sample, const Seams& seams);

  /// Gives the messages of a scheme of its own `sizes` doubles on each graph, and each
  /// robot's message before sample 0 (`initial[g]`: robots x size doubles).
  void carryPayloads(std::array<int, 2> sizes, std::array<std::vector<double>, 2> initial);
  /// Where robot `robot`'s message on graph `g` sent at the end of `sample` is kept.
  std::span<double> outgoingPayload(int g, std::int64_t sample, int robot);
  /// The payloads robot i's in-edges on graph `g` last delivered, in inEdges(i) order.
  std::span<const double> inboxPayloads(int g, int robot) const;
  int payloadSize(int g) const { return payloads_[static_cast<std::size_t>(g)].size; }

  /// Keeps at least `history` samples of sent messages from now on (a comm_delay added
  /// while running). Messages sent before the call stay as old as the history held then:
  /// a delay that reaches further back finds nothing, as when it exceeds the history.
  void growHistory(int history);
  int history() const { return static_cast<int>(history_.size()); }

  /// Inboxes of robot i's in-edges, in Digraph::inEdges(i) order.
  std::span<const EstimationInbox> estimationInboxes(int robot) const;
  std::span<const ControlInbox> controlInboxes(int robot) const;
  /// The same inboxes, for the asynchronous model's delivery (message_channel.hpp), which
  /// fills them at each receiver's own sample instead of deliver().
  std::span<EstimationInbox> arrivingEstimationInboxes(int robot);
  std::span<ControlInbox> arrivingControlInboxes(int robot);
  /// Index of robot i's first in-edge in the graph's edge list (and so in the seams).
  int estimationEdgeBegin(int robot) const { return estimation_.begin[robot]; }
  int controlEdgeBegin(int robot) const { return control_.begin[robot]; }

 private:
  template <typename Message>
  struct LinkTable {
    std::vector<int> begin;                 // per robot, then one past the end
    std::vector<int> sender;                // per edge
    std::vector<InboxOf<Message>> inbox;    // per edge
  };
  const RobotMessage& sentMessage(int robot, std::int64_t stamp) const;
  template <typename Message>
  void deliverTable(std::int64_t sample, LinkTable<Message>& table, std::span<const LinkSeam> links,
                    const Seams& seams, int receiver, PayloadChannel& payload);
  std::span<const double> sentPayload(const PayloadChannel& channel, int robot, std::int64_t stamp) const;
  template <typename Message>
  static LinkTable<Message> makeTable(const Digraph& graph, const std::vector<RobotMessage>& initial);

  LinkTable<EstimateMessage> estimation_;
  LinkTable<ErrorMessage> control_;
  std::vector<RobotMessage> initial_;
  std::vector<std::vector<RobotMessage>> history_;  // [stamp % history][robot]
  std::int64_t lastSent_ = -1;
  std::int64_t firstKept_ = 0;  // the oldest stamp the history holds (it grew since)
  std::array<PayloadChannel, 2> payloads_;  // estimation, control
};

}  // namespace formsim::engine
