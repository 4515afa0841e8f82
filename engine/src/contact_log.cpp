#include "contact_log.hpp"

#include <box2d/b2_contact.h>
#include <box2d/b2_fixture.h>

#include <algorithm>
#include <cassert>

namespace formsim::engine {

const char* contactWithName(ContactWith with) {
  switch (with) {
    case ContactWith::kRobot: return "robot";
    case ContactWith::kObstacle: return "obstacle";
    case ContactWith::kWall: return "wall";
    case ContactWith::kBounds: return "bounds";
  }
  return "?";
}

ContactLog::ContactLog(std::vector<int> robotIds, const WorldDef& world)
    : ids_(std::move(robotIds)),
      now_(ids_.size()),
      recorded_(ids_.size(), {0, 0.0}),
      robots_(ids_.size()),
      lastStart_(ids_.size(), -1.0),
      obstacleLastStart_(world.obstacles.size(), -1.0),
      wallLastStart_(world.walls.size(), -1.0) {}

bool ContactLog::classify(b2Contact* contact, BodyTag& a, BodyTag& b) {
  a = BodyTag::unpack(contact->GetFixtureA()->GetUserData().pointer);
  b = BodyTag::unpack(contact->GetFixtureB()->GetUserData().pointer);
  if (a.index < 0 || b.index < 0) return false;
  if (!a.robot) std::swap(a, b);
  if (!a.robot) return false;  // two static bodies never touch; untagged ones are not ours
  if (b.robot && b.index < a.index) std::swap(a, b);
  return true;
}

void ContactLog::BeginContact(b2Contact* contact) {
  BodyTag a, b;
  if (!classify(contact, a, b)) return;
  begun_.push_back({contact, a, b});
  begunSortedStale_ = true;
  ++touching_;
  ++now_[static_cast<std::size_t>(a.index)].touching;
  if (b.robot) ++now_[static_cast<std::size_t>(b.index)].touching;
}

void ContactLog::EndContact(b2Contact* contact) {
  BodyTag a, b;
  if (!classify(contact, a, b)) return;
  --touching_;
  --now_[static_cast<std::size_t>(a.index)].touching;
  if (b.robot) --now_[static_cast<std::size_t>(b.index)].touching;
  assert(touching_ >= 0);
  // A contact that ends in the step it began in (a graze) keeps its event; its pointer
  // may be reused by Box2D, so it must not collect another contact's impulse.
  if (Begun* begun = findBegun(contact, false)) {
    begun->contact = nullptr;
    begunSortedStale_ = true;
  }
}

ContactLog::Begun* ContactLog::findBegun(const b2Contact* contact, bool sortWhenStale) {
  if (begun_.empty()) return nullptr;
  if (begunSortedStale_ && !sortWhenStale) {
    // Box2D reports ends between beginnings while it updates contacts: a scan, so the
    // sorted copy is rebuilt once per step, when the solver's calls start.
    for (Begun& begun : begun_)
      if (begun.contact == contact) return &begun;
    return nullptr;
  }
  if (begunSortedStale_) {
    // Only live entries: a pointer Box2D reused belongs to the newer contact alone.
    begunSorted_.clear();
    for (std::size_t k = 0; k < begun_.size(); ++k)
      if (begun_[k].contact) begunSorted_.emplace_back(begun_[k].contact, k);
    std::sort(begunSorted_.begin(), begunSorted_.end());
    begunSortedStale_ = false;
  }
  const auto found = std::lower_bound(begunSorted_.begin(), begunSorted_.end(), std::pair{contact, std::size_t{0}});
  if (found == begunSorted_.end() || found->first != contact) return nullptr;
  return &begun_[found->second];
}

void ContactLog::PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) {
  // Called for every touching contact every step; only the ones that began in this step
  // collect their impulse.
  if (Begun* begun = findBegun(contact, true)) {
    for (int k = 0; k < impulse->count; ++k) begun->impulse += impulse->normalImpulses[k];
  }
}

void ContactLog::noteStart(int robot, double t) {
  ++now_[static_cast<std::size_t>(robot)].started;
  ++robots_[static_cast<std::size_t>(robot)].contacts;
  lastStart_[static_cast<std::size_t>(robot)] = t;
}

void ContactLog::afterStep(double t, std::int64_t sample, double physicsStep, std::vector<SimEvent>& events) {
  for (const Begun& begun : begun_) {
    SimEvent event;
    event.sample = sample;
    event.t = t;
    event.kind = EventKind::kContact;
    event.robotIds.push_back(ids_[static_cast<std::size_t>(begun.a.index)]);
    event.contactWith = begun.b.with;
    event.normalImpulse = begun.impulse;
    noteStart(begun.a.index, t);
    if (begun.b.robot) {
      event.robotIds.push_back(ids_[static_cast<std::size_t>(begun.b.index)]);
      noteStart(begun.b.index, t);
      ++robots_[static_cast<std::size_t>(begun.a.index)].robotContacts;
      ++robots_[static_cast<std::size_t>(begun.b.index)].robotContacts;
      ++team_.robotContacts;
    } else {
      event.contactIndex = begun.b.with == ContactWith::kBounds ? -1 : begun.b.index;
      if (begun.b.with == ContactWith::kObstacle) obstacleLastStart_[static_cast<std::size_t>(begun.b.index)] = t;
      if (begun.b.with == ContactWith::kWall) wallLastStart_[static_cast<std::size_t>(begun.b.index)] = t;
    }
    ++team_.contacts;
    ++teamStarted_;
    events.push_back(std::move(event));
  }
  begun_.clear();
  begunSorted_.clear();
  begunSortedStale_ = false;
  if (touching_ == 0) return;
  team_.contactTime += physicsStep;
  teamTime_ += physicsStep;
  for (std::size_t i = 0; i < now_.size(); ++i) {
    if (now_[i].touching == 0) continue;
    now_[i].time += physicsStep;
    robots_[i].contactTime += physicsStep;
  }
}

void ContactLog::fillSample(SampleRecord& record) {
  record.team.contactsStarted = teamStarted_;
  record.team.contactTime = teamTime_;
  teamStarted_ = 0;
  teamTime_ = 0.0;
  for (std::size_t i = 0; i < now_.size(); ++i) {
    const std::pair<int, double> period{now_[i].started, now_[i].time};
    if (period != recorded_[i]) {
      RobotRecord& rec = record.robots[i];
      rec.contactsStarted = period.first;
      rec.contactTime = period.second;
      recorded_[i] = period;
    }
    now_[i].started = 0;
    now_[i].time = 0.0;
  }
}

}  // namespace formsim::engine
