#include <formsim/faults/scheduler.hpp>

#include "kinds/kind.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

namespace formsim::faults {

namespace {

using engine::Role;

std::int64_t toSamples(double seconds, double period) { return engine::samplesIn(seconds, period); }

double drawTime(const TimeSpec& spec, engine::Random& stream) {
  return spec.random ? stream.uniform(spec.low, spec.high) : spec.value;
}

std::string formatSeconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g s", t);
  return buffer;
}

}  // namespace

FaultScheduler::FaultScheduler(const engine::SimulationDef& def, std::vector<FaultDef> faults) : def_(def) {
  estimationEdges_ = def.estimationGraph.edges();
  controlEdges_ = def.controlGraph.edges();
  for (std::size_t e = 0; e < estimationEdges_.size(); ++e)
    estimationIndex_[{estimationEdges_[e].from, estimationEdges_[e].to}] = static_cast<int>(e);
  for (std::size_t e = 0; e < controlEdges_.size(); ++e)
    controlIndex_[{controlEdges_[e].from, controlEdges_[e].to}] = static_cast<int>(e);

  for (std::size_t f = 0; f < faults.size(); ++f) faults_.push_back(makeScheduled(std::move(faults[f]), f));
}

ScheduledFault FaultScheduler::makeScheduled(FaultDef def, std::size_t index) const {
  const double period = def_.controllerPeriod();
  ScheduledFault s;
  s.def = std::move(def);
  // Each fault draws from streams of its own, keyed by its position in the file, so
  // adding a fault never changes another fault's draws.
  engine::Random timing = engine::Random::stream(def_.seed, engine::StreamPurpose::kFaultSchedule, index);
  s.stream = engine::Random::stream(def_.seed, engine::StreamPurpose::kFaultSignal, index);
  s.targetStream = engine::Random::stream(def_.seed, engine::StreamPurpose::kFaultTargets, index);
  s.startSample = toSamples(drawTime(s.def.at, timing), period);
  s.tStart = static_cast<double>(s.startSample) * period;
  if (s.def.duration) {
    s.endSample = s.startSample + std::max<std::int64_t>(1, toSamples(drawTime(*s.def.duration, timing), period));
    s.tEnd = static_cast<double>(s.endSample) * period;
  }
  return s;
}

FaultScheduler::Added FaultScheduler::addFault(FaultDef def, std::int64_t earliestSample) {
  const std::size_t index = faults_.size();
  ScheduledFault scheduled = makeScheduled(std::move(def), index);
  const double period = def_.controllerPeriod();
  if (scheduled.startSample < earliestSample) {
    return {std::nullopt, "it would start at t = " + formatSeconds(scheduled.tStart) +
                              ", before the next sample (t = " +
                              formatSeconds(static_cast<double>(earliestSample) * period) + ")"};
  }
  // Pending events point into faults_; keep them valid across a reallocation.
  std::vector<std::size_t> pending;
  for (const FaultEvent& e : events_) pending.push_back(static_cast<std::size_t>(e.fault - faults_.data()));
  faults_.push_back(std::move(scheduled));
  for (std::size_t i = 0; i < events_.size(); ++i) events_[i].fault = &faults_[pending[i]];
  nextChange_ = std::min(nextChange_, faults_.back().startSample);
  return {index, {}};
}

void FaultScheduler::endFault(std::size_t index, std::int64_t endSample) {
  assert(index < faults_.size());
  ScheduledFault& f = faults_[index];
  if (f.endSample >= 0 && f.endSample <= endSample) return;  // it ends by then anyway
  const double period = def_.controllerPeriod();
  if (!f.active && f.startSample >= endSample) {
    // It never started: cancelled, its end set to its start so that it never will.
    f.endSample = f.startSample;
    f.tEnd = f.tStart;
    f.def.duration = TimeSpec{0.0};
    return;
  }
  f.endSample = endSample;
  f.tEnd = static_cast<double>(f.endSample) * period;
  f.def.duration = TimeSpec{static_cast<double>(f.endSample - f.startSample) * period};
  nextChange_ = std::min(nextChange_, f.endSample);
}

int FaultScheduler::requiredMessageHistory(const engine::SimulationDef& def, const std::vector<FaultDef>& faults) {
  int longest = 1;
  for (const FaultDef& f : faults)
    if (f.kind() == FaultKind::kCommDelay)
      longest = std::max(longest, commDelayHistory(f.as<CommDelay>(), def.controllerPeriod()));
  return longest;
}

void FaultScheduler::describe(std::vector<engine::SnapshotFault>& out) const {
  out.clear();
  for (const ScheduledFault& f : faults_) {
    if (f.cancelled()) continue;
    engine::SnapshotFault shown;
    shown.id = f.def.id;
    shown.kind = std::string(faultKindName(f.def.kind()));
    shown.tStart = f.tStart;
    shown.tEnd = f.tEnd;
    shown.active = f.active;
    for (int r : f.robots) shown.robotIds.push_back(def_.robots[r].id);
    const auto linkIds = [&](const engine::Edge& e) { return std::pair{def_.robots[e.from].id, def_.robots[e.to].id}; };
    for (int e : f.estimationLinks) shown.links.push_back(linkIds(estimationEdges_[e]));
    for (int e : f.controlLinks) shown.links.push_back(linkIds(controlEdges_[e]));
    std::sort(shown.links.begin(), shown.links.end());
    shown.links.erase(std::unique(shown.links.begin(), shown.links.end()), shown.links.end());
    if (f.def.kind() == FaultKind::kPartition) shown.groups = f.def.as<Partition>().groups;
    out.push_back(std::move(shown));
  }
}

std::vector<std::string> FaultScheduler::targetNames(const ScheduledFault& f) const {
  std::vector<std::string> out;
  for (int r : f.robots) out.push_back(std::to_string(def_.robots[r].id));
  auto addLinks = [&](const std::vector<int>& links, const std::vector<engine::Edge>& edges) {
    for (int e : links) {
      std::string name = std::to_string(def_.robots[edges[e].from].id) + "->" + std::to_string(def_.robots[edges[e].to].id);
      if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(std::move(name));
    }
  };
  addLinks(f.estimationLinks, estimationEdges_);
  addLinks(f.controlLinks, controlEdges_);
  return out;
}

void FaultScheduler::resolveTargets(ScheduledFault& fault, const engine::Simulation& sim) {
  const int n = static_cast<int>(def_.robots.size());
  auto indexOf = [this](int id) { return robotIndexOf(def_, id); };
  fault.robots.clear();
  fault.estimationLinks.clear();
  fault.controlLinks.clear();
  const bool estimation = fault.def.graph != GraphSelection::kControl;
  const bool control = fault.def.graph != GraphSelection::kEstimation;
  auto addLink = [&](int from, int to) {
    if (estimation) {
      if (auto it = estimationIndex_.find({from, to}); it != estimationIndex_.end()) fault.estimationLinks.push_back(it->second);
    }
    if (control) {
      if (auto it = controlIndex_.find({from, to}); it != controlIndex_.end()) fault.controlLinks.push_back(it->second);
    }
  };
  auto addRobotLinks = [&](int robot) {
    for (const engine::Edge& e : estimationEdges_)
      if (estimation && (e.from == robot || e.to == robot)) fault.estimationLinks.push_back(estimationIndex_[{e.from, e.to}]);
    for (const engine::Edge& e : controlEdges_)
      if (control && (e.from == robot || e.to == robot)) fault.controlLinks.push_back(controlIndex_[{e.from, e.to}]);
  };
  auto robotsWhere = [&](auto predicate) {
    std::vector<int> out;
    for (int i = 0; i < n; ++i)
      if (sim.seams().robots[i].present && predicate(i)) out.push_back(i);
    return out;
  };
  // Leader switches and partitions name their robots in their own keys.
  const FaultKindSpec& spec = faultKind(fault.def.kind());
  if (spec.targets == TargetsOf::kNone) {
    kindEffects(fault.def.kind()).ownRobots(fault, def_);
    return;
  }
  const bool linkFault = spec.targets == TargetsOf::kLinks;
  std::vector<TargetSpec> targets = fault.def.targets;
  if (targets.empty()) targets.push_back({TargetSpec::Kind::kAll});
  for (const TargetSpec& t : targets) {
    std::vector<int> robots;
    switch (t.kind) {
      case TargetSpec::Kind::kRobot:
      case TargetSpec::Kind::kRobotLinks:
        robots.push_back(indexOf(t.robotId));
        break;
      case TargetSpec::Kind::kLeaders:
        robots = robotsWhere([&](int i) { return sim.role(i) == Role::kLeader; });
        break;
      case TargetSpec::Kind::kFollowers:
        robots = robotsWhere([&](int i) { return sim.role(i) != Role::kLeader; });
        break;
      case TargetSpec::Kind::kRandom: {
        std::vector<int> pool;
        const bool joining = spec.targetsInactive;
        for (int i = 0; i < n; ++i)
          if (sim.seams().robots[i].present != joining) pool.push_back(i);
        // A partial Fisher-Yates shuffle with the fault's own stream.
        const int count = std::min<int>(t.count, static_cast<int>(pool.size()));
        for (int k = 0; k < count; ++k) {
          const int pick = k + static_cast<int>(fault.targetStream.below(static_cast<std::uint64_t>(pool.size() - k)));
          std::swap(pool[k], pool[pick]);
        }
        robots.assign(pool.begin(), pool.begin() + count);
        break;
      }
      case TargetSpec::Kind::kEdge: {
        const int from = indexOf(t.from), to = indexOf(t.to);
        addLink(from, to);
        if (t.bothWays || fault.def.symmetric) addLink(to, from);
        continue;
      }
      case TargetSpec::Kind::kAll:
        if (linkFault) {
          for (std::size_t e = 0; estimation && e < estimationEdges_.size(); ++e) fault.estimationLinks.push_back(static_cast<int>(e));
          for (std::size_t e = 0; control && e < controlEdges_.size(); ++e) fault.controlLinks.push_back(static_cast<int>(e));
          continue;
        }
        for (int i = 0; i < n; ++i) robots.push_back(i);
        break;
    }
    for (int r : robots) {
      if (r < 0) continue;
      if (linkFault) {
        addRobotLinks(r);
      } else {
        fault.robots.push_back(r);
      }
    }
  }
  for (auto* list : {&fault.robots, &fault.estimationLinks, &fault.controlLinks}) {
    std::sort(list->begin(), list->end());
    list->erase(std::unique(list->begin(), list->end()), list->end());
  }
  fault.burstBad.assign(fault.estimationLinks.size() + fault.controlLinks.size(), 0);
}

void FaultScheduler::applyStructure(engine::Simulation& sim) {
  // The seams are rebuilt from the definition and every active fault in file order, so
  // overlapping faults compose and an ending fault leaves no trace.
  engine::Seams& seams = sim.seams();
  const int n = static_cast<int>(def_.robots.size());
  for (int i = 0; i < n; ++i) {
    seams.robots[i] = engine::RobotSeam{};
    seams.robots[i].present = def_.robots[i].active;
  }
  for (auto& link : seams.estimationLinks) link = engine::LinkSeam{};
  for (auto& link : seams.controlLinks) link = engine::LinkSeam{};
  std::vector<Role> roles(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) roles[i] = def_.robots[i].role;
  StructureContext context{seams, roles, def_, estimationEdges_, controlEdges_};
  for (const ScheduledFault& f : faults_)
    if (f.active) kindEffects(f.def.kind()).structure(f, context);
  for (int i = 0; i < n; ++i)
    if (sim.role(i) != roles[i]) sim.setRole(i, roles[i]);
  structuralSentError_.clear();
  for (const auto& r : seams.robots) structuralSentError_.push_back(r.sentEstimateError);
  structuralEstimationDelay_.clear();
  for (const auto& l : seams.estimationLinks) structuralEstimationDelay_.push_back(l.delaySamples);
  structuralControlDelay_.clear();
  for (const auto& l : seams.controlLinks) structuralControlDelay_.push_back(l.delaySamples);
  seams.topologyChanged = true;
}

void FaultScheduler::applySampleEffects(engine::Simulation& sim) {
  const double period = def_.controllerPeriod();
  SampleContext context{sim.seams(), static_cast<double>(sim.sample()) * period, period, structuralSentError_,
                        structuralEstimationDelay_, structuralControlDelay_};
  // Per-message effects are drawn afresh each sample: every fault's last draws are undone
  // first, so that several faults on one link combine.
  for (int index : stochastic_) kindEffects(faults_[index].def.kind()).resetSample(faults_[index], context);
  for (int index : stochastic_) kindEffects(faults_[index].def.kind()).sample(faults_[index], context);
}

void FaultScheduler::beforeSample(engine::Simulation& sim) {
  const std::int64_t k = sim.sample();
  if (k >= nextChange_) {
    // Start and end the faults due now, then rebuild the structural seams once.
    bool changed = false;
    nextChange_ = std::numeric_limits<std::int64_t>::max();
    for (ScheduledFault& f : faults_) {
      if (!f.active && f.startSample == k && (f.endSample < 0 || f.endSample > k)) {
        resolveTargets(f, sim);
        f.active = true;
        changed = true;
        events_.push_back({k, static_cast<double>(k) * def_.controllerPeriod(), true, &f});
      } else if (f.active && f.endSample == k) {
        f.active = false;
        changed = true;
        events_.push_back({k, static_cast<double>(k) * def_.controllerPeriod(), false, &f});
      }
      if (f.startSample > k) nextChange_ = std::min(nextChange_, f.startSample);
      if (f.endSample > k && (f.active || f.startSample > k)) nextChange_ = std::min(nextChange_, f.endSample);
    }
    if (changed) {
      applyStructure(sim);
      stochastic_.clear();
      for (std::size_t i = 0; i < faults_.size(); ++i)
        if (faults_[i].active && kindEffects(faults_[i].def.kind()).perSample &&
            kindEffects(faults_[i].def.kind()).perSample(faults_[i].def))
          stochastic_.push_back(static_cast<int>(i));
    }
  }
  if (!stochastic_.empty()) applySampleEffects(sim);
}

void FaultScheduler::applyStructureAt(engine::Simulation& sim, std::int64_t sample) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    ScheduledFault& f = faults_[i];
    f.active = f.startSample <= sample && (f.endSample < 0 || f.endSample > sample);
    f.targetStream = engine::Random::stream(def_.seed, engine::StreamPurpose::kFaultTargets, i);
    if (f.active) resolveTargets(f, sim);
  }
  applyStructure(sim);
}

std::vector<FaultEvent> FaultScheduler::takeEvents() {
  std::vector<FaultEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace formsim::faults
