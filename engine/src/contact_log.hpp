#pragma once
// Collision accounting from Box2D's contact callbacks: every contact between a robot and
// another robot, an obstacle or a wall that starts is an event, with the normal impulse
// of the step in which the bodies met; the time each robot spends touching is summed
// step by step. The listener only reads: attaching it changes no result of the physics.

#include "body_tag.hpp"

#include <formsim/engine/contacts.hpp>
#include <formsim/engine/records.hpp>
#include <formsim/engine/world_def.hpp>

#include <box2d/b2_world_callbacks.h>

#include <cstdint>
#include <vector>

namespace formsim::engine {

class ContactLog : public b2ContactListener {
 public:
  /// `robotIds` in robot-index order; the world gives the number of obstacles and walls.
  ContactLog(std::vector<int> robotIds, const WorldDef& world);

  void BeginContact(b2Contact* contact) override;
  void EndContact(b2Contact* contact) override;
  void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override;

  /// After each physics step ending at `t` (s), within controller sample `sample`: one
  /// kContact event per contact that started in it, and the step's time in contact.
  void afterStep(double t, std::int64_t sample, double physicsStep, std::vector<SimEvent>& events);
  /// Moves the contacts and contact time since the last sample into `record` (each
  /// robot's and the team's), and starts counting the next period.
  void fillSample(SampleRecord& record);

  const ContactSummary& team() const { return team_; }
  const ContactSummary& robot(int index) const { return robots_[static_cast<std::size_t>(index)]; }
  /// s, when the last contact of a robot, obstacle or wall started; negative: never.
  double lastStart(int robotIndex) const { return lastStart_[static_cast<std::size_t>(robotIndex)]; }
  const std::vector<double>& obstacleLastStarts() const { return obstacleLastStart_; }
  const std::vector<double>& wallLastStarts() const { return wallLastStart_; }

 private:
  struct Begun {
    b2Contact* contact;
    BodyTag a, b;  // a is a robot; b the other body (a robot of higher index, or static)
    double impulse = 0.0;
  };
  struct PerRobot {
    int touching = 0;   // contacts touching now
    int started = 0;    // since the last sample
    double time = 0.0;  // s in contact since the last sample
  };
  // The two bodies as (robot, other), or false when the contact is not one we count.
  static bool classify(b2Contact* contact, BodyTag& a, BodyTag& b);
  void noteStart(int robot, double t);

  // The entry of begun_ for a contact that began in this step, or null. Every touching
  // contact asks every step (PostSolve), so that is a binary search in a sorted copy of
  // their pointers, rebuilt when it is stale and `sortWhenStale`.
  Begun* findBegun(const b2Contact* contact, bool sortWhenStale);

  std::vector<int> ids_;
  std::vector<Begun> begun_;  // in Box2D's callback order, which is deterministic
  std::vector<std::pair<const b2Contact*, std::size_t>> begunSorted_;  // (contact, index in begun_)
  bool begunSortedStale_ = false;
  std::vector<PerRobot> now_;
  // What each robot's record holds now: fillSample writes a record only where that
  // changes, since the record is the robot's own thread's to write (robot_parallel.hpp).
  std::vector<std::pair<int, double>> recorded_;
  std::vector<ContactSummary> robots_;
  ContactSummary team_;
  int touching_ = 0;          // counted contacts touching now
  int teamStarted_ = 0;
  double teamTime_ = 0.0;
  std::vector<double> lastStart_, obstacleLastStart_, wallLastStart_;
};

}  // namespace formsim::engine
