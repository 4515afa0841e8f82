// reference_broadcast: every robot reads the true reference and steers its hand point to
// its slot, u_i = rdot_i^d - alpha_i (r_i - r_i^d), with r_i^d from xi_d itself: no
// estimator, no consensus, no messages. The centralised bound a distributed scheme is
// measured against (docs/schemes.md): only faults that act on the robot itself reach it.
#include "builtin_schemes.hpp"

namespace formsim::engine {

namespace {

class ReferenceBroadcastScheme : public Scheme {
 public:
  std::string name() const override { return "reference_broadcast"; }
  MessageLayout layout() const override { return {}; }
  bool readsReferenceEverywhere() const override { return true; }

  void step(const RobotView& view, std::span<double>, RobotOutput& out) const override {
    const ReferenceSample& ref = *view.reference;
    const Vec2 rotated = rotation(ref.xi.z()) * view.def->offset;
    out.mode = CommandMode::kHandPoint;
    out.desiredPoint = ref.xi.head<2>() + rotated;
    const Vec2 slotVelocity = ref.xidot.head<2>() + ref.xidot.z() * perpendicular(rotated);
    out.command = slotVelocity - view.def->alpha * (view.handPoint - out.desiredPoint);
    out.estimate = ref.xi;
    out.estimateRate = ref.xidot;
  }
};

}  // namespace

SchemeEntry referenceBroadcastEntry() {
  return {"reference_broadcast", "every robot reads the true reference: the centralised bound", {},
          [](const SchemeParams&) -> std::shared_ptr<const Scheme> {
            return std::make_shared<ReferenceBroadcastScheme>();
          }};
}

}  // namespace formsim::engine
