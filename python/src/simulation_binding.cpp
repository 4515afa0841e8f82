// formsim._core.Simulation as Python sees it: names, arguments and docstrings. What each
// method does is in simulation.cpp.
#include "simulation.hpp"

#include <pybind11/stl.h>

namespace formsim::python {

namespace {

constexpr const char* kClassDoc = R"(A scenario being run, one controller sample at a time.

Made by formsim.load() or formsim.loads(). The scenario stays as it was loaded; what is
changed live (faults injected or ended, roles, holds of the reference) is a fault or a
hold a scenario file could hold too, so a live run gives the digest its file would.
A Simulation is used by one thread at a time; stepping releases the GIL.)";

constexpr const char* kStepDoc = R"(Runs one controller sample (T/h physics steps) with its faults.

Returns True when a sample ran, False (and does nothing) once the run is over, so that
``while sim.step(): ...`` visits every sample. Raises SimulationError on the sample whose
state stopped being finite (the run is then over).)";

constexpr const char* kRunDoc = R"(Runs to the simulated time ``until`` (s, rounded to a sample), or to the end.

Releases the GIL while stepping; Ctrl-C raises KeyboardInterrupt between samples and
leaves the simulation where it stopped, ready to go on. A time already passed does
nothing. Raises SimulationError if the state stops being finite.)";

constexpr const char* kStateDoc = R"(The last sample's state: {timeseries.csv column: numpy array, one entry per robot}.

The arrays hold exactly the values of that sample's rows in timeseries.csv (float64 for
numbers, int64 for ``robot`` and the 0/1 flags, ``<U11`` strings for ``role``), robots in
scenario order; ``t`` is the sample's time, one period before ``sim.t``. A scheme's own
columns (docs/schemes.md) come last, as in the file. Raises RuntimeError before the first
step.)";

constexpr const char* kInjectDoc = R"(Adds a fault to the running schedule; returns its id.

``entry`` is a [[faults]] entry as a dict of its TOML keys ({"id": "cut", "kind":
"link_dropout", "targets": ["1->2"], "duration": 5.0}) or as TOML text. It starts at
``at`` (s, rounded to a sample, not before the next one), else at its own ``at`` key,
else at the next sample. It acts exactly as the same entry written in the file. Raises
ScenarioError, with the entry's problems in .diagnostics, when it is refused.)";

constexpr const char* kFrameDoc = R"(The world as it is now, drawn as ``formsim run --frames`` draws it.

Returns a numpy array of shape (height, width, 3), dtype uint8, RGB, top row first. The
scenario's [render] table sets the look; the strip chart and trails show the frames
drawn before. The first call opens the off-screen GL context (OSMesa), about 0.1 s.)";

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation", kClassDoc)
      .def("step", &Simulation::step, kStepDoc)
      .def("run", &Simulation::run, py::arg("until") = py::none(), kRunDoc)
      .def_property_readonly("t", &Simulation::time, "Simulated time (s): samples done times the period T.")
      .def_property_readonly("sample", &Simulation::sample, "Controller samples done.")
      .def_property_readonly("duration", &Simulation::duration, "The scenario's duration (s).")
      .def_property_readonly("period", &Simulation::period, "The controller period T (s).")
      .def_property_readonly("finished", &Simulation::finished,
                             "Whether the run is over (its duration reached, or its state not finite).")
      .def_property_readonly("name", &Simulation::name, "The scenario's name, as summary.json has it.")
      .def("state", &Simulation::state, kStateDoc)
      .def("graphs", &Simulation::graphs,
           "The graphs in effect now, after faults: {'estimation': {...}, 'control': {...}, 'spanning_tree', "
           "'cut_off', 'spectral_radius'}; each graph's 'edges' (m x 2 robot ids, from -> to), 'weights' and "
           "'adjacency' (n x n, a_ij the weight of j -> i). docs/python.md.")
      .def("messages", &Simulation::messages,
           "What each robot holds from its in-edges after the last sample, per graph: 'receiver', 'sender' "
           "(ids), 'sent_at', 'fresh' and 'payload' (edges x message size). docs/python.md.")
      .def("events", &Simulation::events,
           "Every event so far, oldest first: a list of dicts, the lines of events.jsonl.")
      .def("summary", &Simulation::summary, "The run so far as summary.json has it, a dict.")
      .def("digest", &Simulation::digest,
           "The digest of the recorded results so far; summary.json's once the run is over.")
      .def("inject", &Simulation::inject, py::arg("entry"), py::arg("at") = py::none(), kInjectDoc)
      .def("end_fault", &Simulation::endFault, py::arg("id"), py::arg("at") = py::none(),
           "Ends a fault, the scenario's or an injected one, at ``at`` (s) or the next sample;\n"
           "one not started by then never starts. Raises ScenarioError when it cannot.")
      .def("set_role", &Simulation::setRole, py::arg("robot"), py::arg("role"), py::arg("at") = py::none(),
           "Gives robot ``robot`` (its scenario id) the role \"leader\", \"intelligent\" or \"simple\"\n"
           "from ``at`` (s) or the next sample on: a role_change fault, whose id is returned.")
      .def("hold_reference", &Simulation::holdReference, py::arg("position"), py::arg("theta"),
           py::arg("at") = py::none(),
           "Holds the reference xi_d at ``position`` (x, y in m) and heading ``theta`` (rad)\n"
           "from ``at`` (s) or the next sample, as a [[trajectory.holds]] entry would.")
      .def("release_reference", &Simulation::releaseReference, py::arg("at") = py::none(),
           "Gives the reference back to its trajectory from ``at`` (s) or the next sample.")
      .def("frame", &Simulation::frame, py::arg("width") = 1280, py::arg("height") = 720, kFrameDoc)
      .def("__repr__", &Simulation::repr);

  m.def("_open", &Simulation::open, py::arg("path"), py::arg("overrides"), py::arg("live_delay_history"),
        "Opens a scenario file (formsim.load).");
  m.def("_open_text", &Simulation::openText, py::arg("text"), py::arg("name"), py::arg("overrides"),
        py::arg("live_delay_history"), "Opens a scenario from TOML text (formsim.loads).");
}

}  // namespace formsim::python
