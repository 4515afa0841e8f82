// leader_follower: the classic leader-follower structure (docs/schemes.md). A leader
// steers its hand point to its slot of the true reference; every other robot steers to
// its slot relative to one designated neighbour, its predecessor: the in-neighbour of the
// control graph with the largest weight (the first listed among equals). Each robot sends
// the frame it steers by, as its own position implies it, and its hand point's velocity:
//   frame_i = (r_i - R(psi_i) r_iF, psi_i), psi_i the frame's heading it was given,
//   u_i = ff * u_p + rdot_slot - alpha_i (r_i - r_i^d),  r_i^d = frame_p + R(psi_p) r_iF.
// No estimator and no consensus: a follower's error is its predecessor's plus its own, and
// a follower whose predecessor falls silent keeps steering by the last message it heard.
// Its own column in timeseries.csv, `predecessor`, names whom each robot follows.
#include "builtin_schemes.hpp"

#include "../feedback_linearisation.hpp"

#include <algorithm>

namespace formsim::engine {

namespace {

constexpr int kMessageSize = 5;  // frame x, y, theta; hand-point velocity x, y

// The frame a robot at hand point r implies for its slot r_iF, at frame heading psi.
FormationState impliedFrame(const Vec2& handPoint, const Vec2& offset, double psi) {
  const Vec2 origin = handPoint - rotation(psi) * offset;
  return {origin.x(), origin.y(), psi};
}

class LeaderFollowerScheme : public Scheme {
 public:
  explicit LeaderFollowerScheme(double feedforward) : feedforward_(feedforward) {}
  std::string name() const override { return "leader_follower"; }
  MessageLayout layout() const override {
    return {.estimationSize = 0, .controlSize = kMessageSize, .estimateField = 0, .estimateGraph = SchemeGraph::kControl};
  }
  // Whom each robot follows: the predecessor's id, 0 for a leader or a robot with none.
  std::vector<std::string> columns() const override { return {"predecessor"}; }

  void start(const RobotStart& robot, std::span<double>, FormationState& estimate, std::span<double>,
             std::span<double> controlMessage) const override {
    // Before sample 0 a neighbour holds the frame the robot's starting place implies.
    const Eigen::Vector3d& pose = robot.def->startPose;
    estimate = impliedFrame(handPoint(pose, robot.def->type.handOffset), robot.def->offset, pose.z());
    for (int k = 0; k < 3; ++k) controlMessage[static_cast<std::size_t>(k)] = estimate[k];
    controlMessage[3] = controlMessage[4] = 0.0;
  }

  void step(const RobotView& view, std::span<double>, RobotOutput& out) const override {
    out.mode = CommandMode::kHandPoint;
    out.columns[0] = 0.0;
    const Vec2& offset = view.def->offset;
    if (view.role == Role::kLeader && view.reference) {
      const ReferenceSample& ref = *view.reference;
      const Vec2 rotated = rotation(ref.xi.z()) * offset;
      out.desiredPoint = ref.xi.head<2>() + rotated;
      const Vec2 slotVelocity = ref.xidot.head<2>() + ref.xidot.z() * perpendicular(rotated);
      out.command = slotVelocity - view.def->alpha * (view.handPoint - out.desiredPoint);
      send(view, ref.xi.z(), out);
      out.estimate = ref.xi;
      out.estimateRate = ref.xidot;
      return;
    }
    const ReceivedMessage* predecessor = nullptr;
    for (const ReceivedMessage& m : view.control) {
      if (!predecessor || m.weight > predecessor->weight) predecessor = &m;
    }
    if (!predecessor) {  // no one to follow: stand still, and say so
      out.command = Vec2::Zero();
      out.isolated = true;
      out.desiredPoint = view.handPoint;
      send(view, view.pose.z(), out);
      out.estimate = impliedFrame(view.handPoint, offset, view.pose.z());
      return;
    }
    out.columns[0] = predecessor->senderId;
    const std::span<const double> p = predecessor->payload;
    const FormationState frame{p[0], p[1], p[2]};
    const Vec2 predecessorVelocity(p[3], p[4]);
    out.desiredPoint = frame.head<2>() + rotation(frame.z()) * offset;
    out.command = feedforward_ * predecessorVelocity - view.def->alpha * (view.handPoint - out.desiredPoint);
    out.estimate = frame;
    out.estimateRate = {predecessorVelocity.x(), predecessorVelocity.y(), 0.0};
    send(view, frame.z(), out);
  }

 private:
  // The frame as this robot's own position implies it, at the heading it steers by, and
  // its hand point's commanded velocity.
  static void send(const RobotView& view, double psi, RobotOutput& out) {
    const FormationState own = impliedFrame(view.handPoint, view.def->offset, psi);
    for (int k = 0; k < 3; ++k) out.controlMessage[static_cast<std::size_t>(k)] = own[k];
    out.controlMessage[3] = out.command.x();
    out.controlMessage[4] = out.command.y();
  }

  double feedforward_;
};

}  // namespace

SchemeEntry leaderFollowerEntry() {
  return {"leader_follower",
          "each follower steers to its slot relative to one designated neighbour (the control graph's "
          "heaviest in-edge); leaders to the reference",
          {{"feedforward", 1.0, 0.0, 1.0,
            "share of the predecessor's hand-point velocity added to the command (0: feedback only)"}},
          [](const SchemeParams& p) -> std::shared_ptr<const Scheme> {
            return std::make_shared<LeaderFollowerScheme>(p.at("feedforward"));
          }};
}

}  // namespace formsim::engine
