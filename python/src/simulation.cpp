#include "simulation.hpp"

#include "errors.hpp"
#include "interruptible.hpp"
#include "state_arrays.hpp"
#include "team_views.hpp"
#include "toml_from_python.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace formsim::python {

namespace {

std::unique_ptr<Simulation> opened(scenarios::OpenResult result) {
  if (!result.ok()) raiseScenarioError(result.diagnostics, "the scenario has errors");
  warnAll(result.diagnostics);
  return std::make_unique<Simulation>(std::move(result.session));
}

// A live change the session refused: ScenarioError with the entry's problems, if any.
void check(const scenarios::LiveResult& result) {
  if (!result.ok) raiseScenarioError(result.diagnostics, result.message);
}

engine::Role roleNamed(const std::string& name) {
  for (engine::Role role : {engine::Role::kLeader, engine::Role::kIntelligent, engine::Role::kSimple})
    if (name == engine::roleName(role)) return role;
  throw py::value_error("role \"" + name + "\": expected \"leader\", \"intelligent\" or \"simple\"");
}

py::object jsonLoads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace

Simulation::InUse::InUse(const Simulation& owner) : flag_(owner.busy_) {
  if (flag_.exchange(true))
    throw std::runtime_error("this Simulation is in use by another thread: give each thread its own");
}

Simulation::InUse::~InUse() { flag_.store(false); }

Simulation::Simulation(std::unique_ptr<scenarios::Session> session)
    : session_(std::move(session)), finished_(session_->finished()) {
#if FORMSIM_PYTHON_HAVE_RENDER
  frames_ = std::make_unique<FrameRenderer>(session_->scenario());
  session_->addObserver(frames_.get());
#endif
}

Simulation::~Simulation() {
#if FORMSIM_PYTHON_HAVE_RENDER
  session_->removeObserver(frames_.get());
#endif
}

std::unique_ptr<Simulation> Simulation::open(const std::string& path, const std::vector<std::string>& overrides,
                                             double liveDelayHistory) {
  scenarios::OpenResult result;
  {
    // Loading a large team (20,000 robots, k_nearest graphs) takes a while.
    py::gil_scoped_release release;
    result = scenarios::Session::open(path, overrides, {.liveDelayHistory = liveDelayHistory});
  }
  return opened(std::move(result));
}

std::unique_ptr<Simulation> Simulation::openText(const std::string& text, const std::string& name,
                                                 const std::vector<std::string>& overrides,
                                                 double liveDelayHistory) {
  scenarios::OpenResult result;
  {
    py::gil_scoped_release release;
    result = scenarios::Session::fromText(text, name, overrides, {.liveDelayHistory = liveDelayHistory});
  }
  return opened(std::move(result));
}

void Simulation::raiseIfFailed() {
  const auto& failure = session_->simulation().failure();
  if (!failure || failureReported_) return;
  failureReported_ = true;
  raiseSimulationError(failure->message());
}

void Simulation::stepOnce() {
  session_->step();
  samplesDone_.store(session_->sample());
  finished_.store(session_->finished());
}

bool Simulation::step() {
  InUse use(*this);
  if (session_->finished()) return false;
  {
    py::gil_scoped_release release;
    stepOnce();
  }
  raiseIfFailed();
  return true;
}

void Simulation::run(std::optional<double> until) {
  InUse use(*this);
  if (until && !std::isfinite(*until)) throw py::value_error("until must be a finite time in s");
  const engine::SimulationDef& def = session_->simulation().def();
  const std::int64_t target = until ? std::min(def.sampleAt(*until), def.totalSamples())
                                    : def.totalSamples();
  if (until && target < session_->sample()) {
    throw py::value_error("until = " + py::str(py::float_(*until)).cast<std::string>() + " s is before the time now, t = " +
                          py::str(py::float_(session_->time())).cast<std::string>() + " s: a run only goes forward");
  }
  // Slices of about 10 ms of stepping, so that Ctrl-C is seen between them.
  runInSlices([&] {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(kSliceSeconds);
    while (session_->sample() < target && !session_->finished()) {
      stepOnce();
      if (std::chrono::steady_clock::now() >= end) break;
    }
    return session_->sample() < target && !session_->finished();
  });
  raiseIfFailed();
}

py::dict Simulation::state() const {
  InUse use(*this);
  if (session_->sample() == 0) throw std::runtime_error("no sample has run yet: call step() first");
  return stateArrays(session_->lastRecord());
}

py::dict Simulation::graphs() const {
  InUse use(*this);
  return graphArrays(session_->simulation());
}

py::dict Simulation::messages() const {
  InUse use(*this);
  return messageArrays(session_->simulation());
}

py::list Simulation::events() const {
  InUse use(*this);
  std::string lines = "[";
  for (const scenarios::SessionEvent& event : session_->events()) {
    if (lines.size() > 1) lines += ',';
    lines += event.json;
  }
  return jsonLoads(lines + "]");
}

py::object Simulation::summary() const {
  InUse use(*this);
  return jsonLoads(session_->summaryJson());
}

std::string Simulation::digest() const {
  InUse use(*this);
  return session_->digest();
}

std::string Simulation::inject(const py::object& entry, std::optional<double> at) {
  InUse use(*this);
  if (PyUnicode_Check(entry.ptr())) {
    const scenarios::LiveResult result = session_->inject(entry.cast<std::string>(), at);
    check(result);
    return result.faultId;
  }
  const scenarios::LiveResult result = session_->inject(tomlTable(entry), at);
  check(result);
  return result.faultId;
}

void Simulation::endFault(const std::string& id, std::optional<double> at) {
  InUse use(*this);
  check(session_->endFault(id, at));
}

std::string Simulation::setRole(int robot, const std::string& role, std::optional<double> at) {
  InUse use(*this);
  const scenarios::LiveResult result = session_->setRole(robot, roleNamed(role), at);
  check(result);
  return result.faultId;
}

void Simulation::holdReference(std::pair<double, double> position, double theta, std::optional<double> at) {
  InUse use(*this);
  check(session_->holdReference(engine::Vec2(position.first, position.second), theta, at));
}

void Simulation::releaseReference(std::optional<double> at) {
  InUse use(*this);
  check(session_->releaseReference(at));
}

py::array_t<std::uint8_t> Simulation::frame(int width, int height) {
  InUse use(*this);
  // The sizes `formsim run --size` takes.
  if (width < 16 || height < 16 || width > 7680 || height > 4320)
    throw py::value_error("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                          ": expected 16x16 to 7680x4320");
#if FORMSIM_PYTHON_HAVE_RENDER
  py::array_t<std::uint8_t> image({height, width, 3});
  std::uint8_t* pixels = image.mutable_data();
  std::string error;
  bool drawn = false;
  {
    py::gil_scoped_release release;
    engine::WorldSnapshot snapshot;
    session_->fillSnapshot(snapshot);
    drawn = frames_->draw(snapshot, width, height, pixels, error);
  }
  if (!drawn) throw std::runtime_error("cannot draw a frame: " + error);
  return image;
#else
  throw std::runtime_error("this formsim was built without the renderer (FORMSIM_BUILD_RENDER=OFF)");
#endif
}

std::string Simulation::repr() const {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, " at t = %.6g s of %.6g s, %zu robots>", time(), duration(),
                session_->simulation().def().robots.size());
  return "<formsim.Simulation '" + name() + "'" + buffer;
}

}  // namespace formsim::python
