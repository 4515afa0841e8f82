// The session's state and its step: the simulation with its fault scheduler, and the
// record of the run (events, digest, team history, expectations). Live control is in
// session_live.cpp.
#include "session_state.hpp"

#include <formsim/scenarios/loader.hpp>
#include <formsim/scenarios/summary.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>

namespace formsim::scenarios {

namespace {

// Keeps only what the scenario's expectations watch.
ExpectationRecorder recorderFor(const ScenarioDef& s) {
  std::vector<int> ids;
  std::vector<engine::Role> roles;
  for (const engine::RobotDef& r : s.sim.robots) {
    ids.push_back(r.id);
    roles.push_back(r.role);
  }
  return ExpectationRecorder(s.expectations, ids, roles, s.sim.controllerPeriod());
}

std::string_view eventType(const std::string& line) {
  const std::string_view key = "\"type\":\"";
  const std::size_t at = line.find(key);
  if (at == std::string::npos) return {};
  const std::size_t begin = at + key.size();
  return std::string_view(line).substr(begin, line.find('"', begin) - begin);
}

OpenResult openLoaded(LoadResult loaded, SessionOptions options) {
  OpenResult out;
  out.diagnostics = std::move(loaded.diagnostics);
  if (!loaded.scenario) return out;
  out.session = std::make_unique<Session>(std::move(*loaded.scenario), std::move(options));
  std::vector<std::string> warnings;
  for (const Diagnostic& d : out.diagnostics)
    if (d.severity == Severity::kWarning) warnings.push_back(d.format());
  out.session->recordWarnings(warnings);
  return out;
}

}  // namespace

Session::State::State(ScenarioDef s, SessionOptions o)
    : scenario(std::move(s)),
      options(std::move(o)),
      run(scenario.sim, scenario.faults, options.liveDelayHistory),
      sim(run.sim()),
      scheduler(run.scheduler()),
      expectations(recorderFor(scenario)) {
  digest.add(timeseriesHeader(scenario.sim.safety.enabled, sim.lastRecord().schemeColumns));
}

void Session::State::record(SessionEvent event) {
  digest.add(event.json);
  if (outputs) outputs->writeEventLine(event.json);
  event.type = std::string(eventType(event.json));
  event.json.pop_back();  // the newline
  events.push_back(std::move(event));
}

void Session::State::afterSample() {
  for (const faults::FaultEvent& e : scheduler.takeEvents()) {
    SessionEvent event;
    event.sample = e.sample;
    event.t = e.t;
    event.targets = scheduler.targetNames(*e.fault);
    event.json = faultEventLine(e, event.targets);
    event.faultId = e.fault->def.id;
    event.faultKind = faults::faultKindName(e.fault->def.kind());
    record(std::move(event));
  }
  for (const engine::SimEvent& e : sim.takeEvents()) {
    if (e.kind == engine::EventKind::kTopology) noteTopology(e);
    SessionEvent event;
    event.sample = e.sample;
    event.t = e.t;
    event.json = eventLine(e);
    event.robots = e.robotIds;
    event.spanningTree = e.spanningTree;
    event.quantity = e.quantity;
    record(std::move(event));
  }
  if (sim.failure()) return;  // the sample that broke is in the events, not in the record
  const engine::SampleRecord& last = sim.lastRecord();
  history.add(last.t, last.team);
  expectations.add(last);
  if (last.sample % scenario.output.recordEvery == 0) {
    rows.clear();
    appendTimeseriesRows(last, rows);
    digest.add(rows);
    if (outputs) outputs->writeRows(rows);
  }
}

void Session::State::noteTopology(const engine::SimEvent& e) {
  // The radius is that of the paper's sampled estimator (eq. 3) on the graphs now in
  // effect; it says nothing of another scheme's. Above 1 its estimates grow without bound,
  // exponentially, from any error not exactly zero. At 1 (robots cut off from every
  // leader) they drift instead, which the spanning-tree verdict of the same event says.
  constexpr double kUnstable = 1.0 + 1e-6;
  if (sim.def().scheme) return;
  if (e.estimatorSpectralRadius < kUnstable) {
    divergence.reset();
    return;
  }
  const double errorNow = sim.sample() > 0 ? sim.lastRecord().team.estimationError : 0.0;
  divergence = Divergence{e.t, e.estimatorSpectralRadius, errorNow};
  if (e.sample == 0) return;  // the scenario's own graphs: the loader warned already
  char text[200];
  std::snprintf(text, sizeof text,
                "t = %.6g s: the estimation graph in effect now makes the sampled estimator diverge (spectral "
                "radius %.4g >= 1, gamma T = %.4g): the estimates will grow without bound",
                e.t, e.estimatorSpectralRadius, sim.def().gamma * sim.def().controllerPeriod());
  notices.emplace_back(text);
}

std::vector<std::string> Session::takeNotices() {
  std::vector<std::string> out;
  out.swap(state_->notices);
  return out;
}

Session::Session(ScenarioDef scenario, SessionOptions options)
    : state_(std::make_unique<State>(std::move(scenario), std::move(options))) {}

Session::~Session() = default;

OpenResult Session::open(const std::string& path, std::span<const std::string> overrides,
                         SessionOptions options) {
  return openLoaded(loadScenarioFile(path, overrides), std::move(options));
}

OpenResult Session::fromText(const std::string& text, const std::string& name,
                             std::span<const std::string> overrides, SessionOptions options) {
  return openLoaded(loadScenarioText(text, name, overrides), std::move(options));
}

const ScenarioDef& Session::scenario() const { return state_->scenario; }
const engine::Simulation& Session::simulation() const { return state_->sim; }
const faults::FaultScheduler& Session::faults() const { return state_->scheduler; }

bool Session::step() {
  State& s = *state_;
  if (s.sim.finished()) return false;
  // Wall time is read here, outside the simulation, only for the summary's speed figures;
  // it counts what observers (frames) cost, as a person waiting for the run sees it.
  const auto start = std::chrono::steady_clock::now();
  const bool advanced = s.run.advance();  // false: the state stopped being finite
  if (s.sim.cutShort()) return false;    // a stop within the sample: nothing of it to record
  s.afterSample();
  for (SessionObserver* observer : s.observers) observer->afterSample(*this);
  s.wallSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return advanced;
}

bool Session::runUntil(double t, const std::atomic<bool>* stop) {
  const auto target = std::min(state_->sim.def().sampleAt(t), state_->sim.def().totalSamples());
  if (stop) setStopFlag(stop);
  while (sample() < target && !finished()) {
    if (stop && stop->load()) return false;
    step();
  }
  return !state_->sim.cutShort();
}

void Session::setStopFlag(const std::atomic<bool>* stop) { state_->run.sim().setStopFlag(stop); }

bool Session::run(const std::atomic<bool>* stop) { return runUntil(duration(), stop); }

std::int64_t Session::sample() const { return state_->sim.sample(); }
double Session::time() const {
  return static_cast<double>(state_->sim.sample()) * state_->sim.def().controllerPeriod();
}
double Session::duration() const { return state_->sim.def().duration; }
bool Session::finished() const { return state_->sim.finished(); }
const engine::SampleRecord& Session::lastRecord() const { return state_->sim.lastRecord(); }
const std::vector<SessionEvent>& Session::events() const { return state_->events; }
std::string Session::digest() const { return state_->digest.hex(); }
double Session::wallSeconds() const { return state_->wallSeconds; }

faults::FaultOutcome Session::State::outcomeOf(const faults::ScheduledFault& f) const {
  double next = -1.0;  // the next fault to start after this one ends this one's judgement
  for (const faults::ScheduledFault& g : scheduler.schedule())
    if (!g.cancelled() && g.tStart > f.tStart && (next < 0 || g.tStart < next)) next = g.tStart;
  return history.outcome(f, scenario.recovery, sim.def().controllerPeriod(), next);
}

std::vector<ExpectationResult> Session::expectations() const {
  const State& s = *state_;
  // `through_recovery` windows end where each fault's summary entry says its recovery did.
  const auto& schedule = s.scheduler.schedule();
  std::vector<double> recoveryEnds;
  for (const faults::ScheduledFault& f : schedule)
    recoveryEnds.push_back(f.cancelled() ? f.tStart : s.outcomeOf(f).windowEnd);
  return s.expectations.judge(schedule, &recoveryEnds);
}

std::string Session::summaryJson() const {
  const State& s = *state_;
  RunFacts facts{s.wallSeconds, s.divergence, digest(), {}, expectations()};
  for (const faults::ScheduledFault& f : s.scheduler.schedule()) {
    if (f.cancelled()) continue;
    facts.faults.push_back({&f, s.scheduler.targetNames(f), s.outcomeOf(f)});
  }
  return scenarios::summaryJson(s.scenario, s.sim, facts);
}

void Session::fillSnapshot(engine::WorldSnapshot& snapshot) const {
  state_->sim.fillSnapshot(snapshot);
  snapshot.scenarioName = state_->scenario.name;
  state_->scheduler.describe(snapshot.faults);
}

void Session::applyFaultStructureAt(double t) {
  state_->scheduler.applyStructureAt(state_->sim, state_->sim.def().sampleAt(t));
}

void Session::recordWarnings(std::span<const std::string> warnings) {
  if (state_->sim.sample() > 0) return;
  for (const std::string& warning : warnings) {
    SessionEvent event;
    event.json = warningEventLine(warning);
    state_->record(std::move(event));
  }
}

void Session::addObserver(SessionObserver* observer) { state_->observers.push_back(observer); }

void Session::removeObserver(SessionObserver* observer) {
  auto& list = state_->observers;
  list.erase(std::remove(list.begin(), list.end(), observer), list.end());
}

void Session::attachOutputs(RunOutputs* outputs) {
  State& s = *state_;
  s.outputs = outputs;
  if (!outputs || s.sim.sample() > 0) return;
  for (const SessionEvent& e : s.events) outputs->writeEventLine(e.json + "\n");
}

}  // namespace formsim::scenarios
