// formsim._core: the compiled half of the formsim package. The package's own modules
// (formsim/__init__.py and the rest) give the public functions their Python form.
#include "batch_binding.hpp"
#include "simulation.hpp"
#include "state_arrays.hpp"

#include <pybind11/pybind11.h>

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "The compiled part of formsim: the library Session as formsim.Simulation, and whole runs.";
  formsim::python::bindSimulation(m);
  formsim::python::bindBatch(m);
  m.def("_timeseries_columns", &formsim::python::timeseriesColumnKinds, py::arg("safety_layer") = false,
        "[(name, 'number' | 'integer' | 'role')] of timeseries.csv, in file order; with safety_layer, the "
        "safety layer's column too.");
  m.attr("__version__") = FORMSIM_VERSION;
#if FORMSIM_PYTHON_HAVE_RENDER
  m.attr("_has_renderer") = true;
#else
  m.attr("_has_renderer") = false;
#endif
}
