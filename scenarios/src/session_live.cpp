// Live control of a session: every change is a fault added to the running scheduler, the
// end of one, or a hold of the reference, at a sample boundary. A fault added live takes
// the next index of the schedule and draws from that index's streams, as a file's fault at
// that position does, which is why a live run and its saved file give the same digest.
#include "session_state.hpp"
#include <formsim/scenarios/toml_parse.hpp>

#include "diagnostic_sink.hpp"
#include "fault_readers.hpp"
#include "toml_reader.hpp"

#include <formsim/engine/physical_limits.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace formsim::scenarios {

namespace {

// The file name messages about a live fault entry give.
constexpr const char* kLiveSource = "inject";

std::string secondsText(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g s", t);
  return buffer;
}

LiveResult refused(std::string message, std::vector<Diagnostic> diagnostics = {}) {
  LiveResult out;
  out.message = std::move(message);
  out.diagnostics = std::move(diagnostics);
  return out;
}

LiveResult done(std::string message, double t, std::string faultId = {}) {
  LiveResult out;
  out.ok = true;
  out.message = std::move(message);
  out.t = t;
  out.faultId = std::move(faultId);
  return out;
}

}  // namespace

// The sample a live change takes effect at: `at` rounded, or the next one; nullopt when
// `at` is before the next sample or the run is over.
static std::optional<std::int64_t> changeSample(const engine::Simulation& sim, std::optional<double> at,
                                                std::string& why) {
  const double period = sim.def().controllerPeriod();
  const double now = static_cast<double>(sim.sample()) * period;
  if (sim.finished()) {
    why = "the run is over (t = " + secondsText(now) + ")";
    return std::nullopt;
  }
  if (!at) return sim.sample();
  if (!std::isfinite(*at) || *at > engine::limits::kTime.max) {
    why = "at = " + secondsText(*at) + " is not a time of the run (0 to 1e9 s)";
    return std::nullopt;
  }
  if (*at < now - 0.5 * period) {
    why = "at = " + secondsText(*at) + " is before the next sample (t = " + secondsText(now) + ")";
    return std::nullopt;
  }
  return sim.def().sampleAt(*at);
}

LiveResult Session::inject(std::string_view entryToml, std::optional<double> at) {
  toml::table entry;
  try {
    entry = parseToml(entryToml, std::string_view(kLiveSource));
  } catch (const toml::parse_error& error) {
    DiagnosticSink sink(kLiveSource);
    sink.error(error.source(), "", "TOML syntax error: " + std::string(error.description()));
    return refused("the fault entry is not valid TOML", sink.takeSorted());
  }
  return inject(entry, at);
}

LiveResult Session::inject(const toml::table& given, std::optional<double> at) {
  State& s = *state_;
  std::string why;
  const auto start = changeSample(s.sim, at, why);
  if (!start) return refused("cannot inject: " + why);
  const double period = s.sim.def().controllerPeriod();
  toml::table entry = given;
  if (at || !entry.contains("at")) entry.insert_or_assign("at", static_cast<double>(*start) * period);

  std::vector<std::string> taken;
  for (const faults::ScheduledFault& f : s.scheduler.schedule()) taken.push_back(f.def.id);
  DiagnosticSink sink(kLiveSource);
  std::optional<faults::FaultDef> def =
      readLiveFault(entry, s.scheduler.schedule().size(), taken, s.sim.def(), sink);
  std::vector<Diagnostic> diagnostics = sink.takeSorted();
  if (!def) return refused("the fault entry has errors", std::move(diagnostics));

  if (def->kind() == faults::FaultKind::kCommDelay) {
    // A delay reaches back to messages sent before it starts. The history grows now, so
    // it holds what was sent from now on; the delay is exact when that, plus the history
    // kept already, covers it.
    const int needed = faults::FaultScheduler::requiredMessageHistory(s.sim.def(), {*def});
    const double earliest = def->at.random ? def->at.low : def->at.value;
    const std::int64_t lead = s.sim.def().sampleAt(earliest) - s.sim.sample();
    if (needed > s.sim.messageHistory() && lead < needed - s.sim.messageHistory()) {
      const double kept = static_cast<double>(s.sim.messageHistory() - 1) * period;
      return refused("comm_delay " + def->id + " reaches " + secondsText((needed - 1) * period) +
                         " back, and the session keeps " + secondsText(kept) + " of sent messages: " +
                         "inject it to start at t >= " +
                         secondsText(static_cast<double>(s.sim.sample() + needed - s.sim.messageHistory()) * period) +
                         ", or open the session with a longer live delay history",
                     std::move(diagnostics));
    }
    s.sim.reserveMessageHistory(needed);
  }
  const std::string id = def->id;
  const std::string kind(faults::faultKindName(def->kind()));
  const auto added = s.scheduler.addFault(std::move(*def), s.sim.sample());
  if (!added.index) return refused("cannot inject " + id + ": " + added.error, std::move(diagnostics));
  const double t = s.scheduler.schedule()[*added.index].tStart;
  LiveResult out = done("injected " + id + " (" + kind + ") at t = " + secondsText(t), t, id);
  out.diagnostics = std::move(diagnostics);
  return out;
}

LiveResult Session::endFault(std::string_view id, std::optional<double> at) {
  State& s = *state_;
  const auto index = faultIndex(id);
  if (!index) return refused("no fault \"" + std::string(id) + "\" in this run");
  std::string why;
  const auto end = changeSample(s.sim, at, why);
  if (!end) return refused("cannot end " + std::string(id) + ": " + why);
  const faults::ScheduledFault& f = s.scheduler.schedule()[*index];
  if (f.cancelled() || (f.endSample >= 0 && f.endSample <= *end))
    return refused("fault " + std::string(id) + " is over by then already");
  const bool started = f.active || f.startSample < *end;
  s.scheduler.endFault(*index, *end);
  if (*index < fileFaultCount()) {
    auto& ended = s.endedFileFaults;
    auto it = std::lower_bound(ended.begin(), ended.end(), *index);
    if (it == ended.end() || *it != *index) ended.insert(it, *index);
  }
  const double t = static_cast<double>(*end) * s.sim.def().controllerPeriod();
  return done(std::string(started ? "ended " : "cancelled ") + std::string(id) + " at t = " + secondsText(t), t,
              std::string(id));
}

LiveResult Session::setRole(int robotId, engine::Role role, std::optional<double> at) {
  State& s = *state_;
  if (s.scenario.robotIndex(robotId) < 0) return refused("no robot " + std::to_string(robotId) + " in the scenario");
  std::string why;
  const auto start = changeSample(s.sim, at, why);
  if (!start) return refused("cannot change a role: " + why);
  faults::FaultDef def = faults::makeFault(faults::FaultKind::kRoleChange);
  def.at = faults::TimeSpec{static_cast<double>(*start) * s.sim.def().controllerPeriod()};
  def.targets.push_back({.kind = faults::TargetSpec::Kind::kRobot, .robotId = robotId});
  def.as<faults::RoleChange>().role = role;
  do {
    def.id = "role" + std::to_string(++s.roleChanges) + "_" + std::to_string(robotId) + "_" + engine::roleName(role);
  } while (faultIndex(def.id));
  const std::string id = def.id;
  const auto added = s.scheduler.addFault(std::move(def), s.sim.sample());
  if (!added.index) return refused("cannot change a role: " + added.error);
  const double t = s.scheduler.schedule()[*added.index].tStart;
  return done("robot " + std::to_string(robotId) + " becomes " + engine::roleName(role) + " at t = " + secondsText(t) +
                  " (" + id + ")",
              t, id);
}

LiveResult Session::State::addHold(engine::ReferenceHold hold, std::optional<double> at) {
  State& s = *this;
  std::string why;
  const auto start = changeSample(s.sim, at, why);
  if (!start) return refused("cannot move the reference: " + why);
  hold.t = static_cast<double>(*start) * s.sim.def().controllerPeriod();
  s.sim.appendReferenceHold(hold);
  auto same = std::find_if(s.liveHolds.begin(), s.liveHolds.end(),
                           [&](const engine::ReferenceHold& h) { return h.t == hold.t; });
  if (same != s.liveHolds.end()) s.liveHolds.erase(same);
  s.liveHolds.push_back(hold);
  std::stable_sort(s.liveHolds.begin(), s.liveHolds.end(),
                   [](const engine::ReferenceHold& a, const engine::ReferenceHold& b) { return a.t < b.t; });
  return done(std::string(hold.release ? "reference released" : "reference held") + " at t = " + secondsText(hold.t),
              hold.t);
}

LiveResult Session::holdReference(const engine::Vec2& position, double theta, std::optional<double> at) {
  // The same ranges as a hold in a file, checked now: a bad hold would fail a sample later.
  const auto inRange = [](double v, const engine::limits::Range& r) { return std::isfinite(v) && v >= r.min && v <= r.max; };
  if (!inRange(position.x(), engine::limits::kCoordinate) || !inRange(position.y(), engine::limits::kCoordinate) ||
      !inRange(theta, engine::limits::kAngle)) {
    return refused("cannot hold the reference at (" + formatNumber(position.x()) + ", " + formatNumber(position.y()) +
                   "), theta " + formatNumber(theta) + ": the coordinates must be finite and within " +
                   formatNumber(engine::limits::kCoordinate.max) + " m, theta within " +
                   formatNumber(engine::limits::kAngle.max) + " rad");
  }
  engine::ReferenceHold hold;
  hold.position = position;
  hold.theta = theta;
  return state_->addHold(hold, at);
}

LiveResult Session::releaseReference(std::optional<double> at) {
  engine::ReferenceHold hold;
  hold.release = true;
  return state_->addHold(hold, at);
}

std::size_t Session::fileFaultCount() const { return state_->scenario.faults.size(); }
const std::vector<std::size_t>& Session::endedFileFaults() const { return state_->endedFileFaults; }
const std::vector<engine::ReferenceHold>& Session::liveHolds() const { return state_->liveHolds; }

std::optional<std::size_t> Session::faultIndex(std::string_view id) const {
  const auto& schedule = state_->scheduler.schedule();
  for (std::size_t i = 0; i < schedule.size(); ++i)
    if (schedule[i].def.id == id) return i;
  return std::nullopt;
}

bool Session::inForce(std::size_t index) const {
  const faults::ScheduledFault& f = state_->scheduler.schedule()[index];
  const std::int64_t k = state_->sim.sample();
  return !f.cancelled() && f.startSample <= k && (f.endSample < 0 || f.endSample > k);
}

}  // namespace formsim::scenarios
