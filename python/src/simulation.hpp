#pragma once
// formsim.Simulation: a scenarios::Session driven from Python. Each method is a thin call
// into the Session; what this adds is the Python side of things: numpy arrays, dicts,
// exceptions, the GIL given up while stepping, and a guard against two threads using one
// simulation at once (the Session is not thread-safe, and with the GIL released nothing
// else would stop them).
#include "frame_renderer.hpp"

#include <formsim/scenarios/session.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace formsim::python {

namespace py = pybind11;

class Simulation {
 public:
  explicit Simulation(std::unique_ptr<scenarios::Session> session);
  ~Simulation();

  /// Opens a file or text; raises ScenarioError on errors, warns ScenarioWarning.
  static std::unique_ptr<Simulation> open(const std::string& path, const std::vector<std::string>& overrides,
                                          double liveDelayHistory);
  static std::unique_ptr<Simulation> openText(const std::string& text, const std::string& name,
                                              const std::vector<std::string>& overrides, double liveDelayHistory);

  bool step();
  void run(std::optional<double> until);
  // Read from a copy kept after every sample, so that another thread may watch the
  // progress of a run; the scenario's values never change.
  double time() const { return static_cast<double>(samplesDone_.load()) * period(); }
  std::int64_t sample() const { return samplesDone_.load(); }
  bool finished() const { return finished_.load(); }
  double duration() const { return session_->duration(); }
  double period() const { return session_->simulation().def().controllerPeriod(); }
  const std::string& name() const { return session_->scenario().name; }

  py::dict state() const;
  py::dict graphs() const;
  py::dict messages() const;
  py::list events() const;
  py::object summary() const;
  std::string digest() const;

  std::string inject(const py::object& entry, std::optional<double> at);
  void endFault(const std::string& id, std::optional<double> at);
  std::string setRole(int robot, const std::string& role, std::optional<double> at);
  void holdReference(std::pair<double, double> position, double theta, std::optional<double> at);
  void releaseReference(std::optional<double> at);

  py::array_t<std::uint8_t> frame(int width, int height);
  std::string repr() const;

 private:
  // Held by whichever call is using the session; a second thread gets an error instead of
  // a data race.
  class InUse {
   public:
    explicit InUse(const Simulation& owner);
    ~InUse();
    InUse(const InUse&) = delete;
    InUse& operator=(const InUse&) = delete;

   private:
    std::atomic<bool>& flag_;
  };

  /// Raises SimulationError once for a run that stopped on a non-finite state.
  void raiseIfFailed();
  /// One sample, and the copies of its progress.
  void stepOnce();

  std::unique_ptr<scenarios::Session> session_;
  mutable std::atomic<bool> busy_{false};
  std::atomic<std::int64_t> samplesDone_{0};
  std::atomic<bool> finished_{false};
  bool failureReported_ = false;
#if FORMSIM_PYTHON_HAVE_RENDER
  std::unique_ptr<FrameRenderer> frames_;
#endif
};

/// Defines formsim._core.Simulation and the functions that open one.
void bindSimulation(py::module_& module);

}  // namespace formsim::python
