"""The package's surface: the names the issue fixed, a docstring on each, and type stubs
that list exactly what the compiled module has."""
import ast
import inspect
import pathlib

import pytest

import formsim
from formsim import _core
from conftest import CASE1, scenario

SURFACE = ["load", "loads", "run", "read_run", "check", "Simulation", "ScenarioError", "SimulationError"]
SIMULATION = ["step", "run", "t", "sample", "duration", "state", "inject", "end_fault", "set_role",
              "hold_reference", "release_reference", "events", "summary", "digest", "frame"]


def test_the_names_of_the_contract_are_there():
    for name in SURFACE:
        assert name in formsim.__all__ and hasattr(formsim, name), name
    for name in SIMULATION:
        assert hasattr(formsim.Simulation, name), name
    assert set(formsim.__all__) <= set(dir(formsim))


def test_help_says_what_each_does():
    assert formsim.load.__doc__.startswith("Loads a scenario file as a Simulation")
    assert "ScenarioError" in formsim.load.__doc__
    for name in formsim.__all__:
        doc = inspect.getdoc(getattr(formsim, name))
        assert doc and len(doc) > 40, name
    for name in SIMULATION + ["period", "finished", "name"]:
        doc = inspect.getdoc(getattr(formsim.Simulation, name))
        assert doc and len(doc) > 20, name
    # pybind11 puts the signature first: the arguments are named in help().
    assert formsim.Simulation.inject.__doc__.startswith("inject(self: formsim._core.Simulation, entry: object, at")


def stub_names(tree):
    names = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        elif isinstance(node, ast.FunctionDef):
            names[node.name] = None
        elif isinstance(node, ast.AnnAssign):
            names[node.target.id] = None
    return names


def test_the_stubs_list_exactly_what_the_module_has():
    stubs = stub_names(ast.parse(pathlib.Path(_core.__file__).with_name("_core.pyi").read_text()))
    compiled = {n for n in dir(_core) if not n.startswith("__")}
    assert set(stubs) == compiled
    methods = {n for n in dir(_core.Simulation) if not n.startswith("__")}
    assert stubs["Simulation"] == methods
    assert pathlib.Path(_core.__file__).with_name("py.typed").exists()


def test_timeseries_columns_are_the_csv_header(tmp_path):
    result = formsim.run(CASE1, out=tmp_path, overrides={"simulation.duration": 12.0})
    header = (tmp_path / "timeseries.csv").read_text().splitlines()[0]
    assert header.split(",") == formsim.timeseries_columns()
    assert result.completed


def test_a_run_with_the_safety_layer_has_its_column_last(tmp_path):
    formsim.run(scenario("safety/crossing_formations.toml"), out=tmp_path, overrides={"simulation.duration": 2.0})
    header = (tmp_path / "timeseries.csv").read_text().splitlines()[0]
    assert header.split(",") == formsim.timeseries_columns(safety_layer=True)
    assert formsim.timeseries_columns(safety_layer=True)[-1] == "safety_correction"
    assert formsim.timeseries_columns(safety_layer=True)[:-1] == formsim.timeseries_columns()


def test_the_package_says_its_version_and_shows_only_its_api():
    assert formsim.__version__ == "0.1.0"
    shown = [n for n in dir(formsim) if not n.startswith("_")]
    assert shown == sorted(formsim.__all__)
    for name in ("Any", "List", "math", "os", "numbers"):
        assert name not in dir(formsim)


def test_numpy_arrays_and_scalars_are_taken_where_lists_and_numbers_are():
    import numpy as np
    ids = np.array([1, 2, 3, 4])
    sim = formsim.load(CASE1)
    sim.inject({"id": "a", "kind": "robot_loss", "targets": ids[1:2]}, at=np.float64(1.0))
    sim.inject({"id": "b", "kind": "robot_loss", "targets": [np.int64(3)]}, at=1.5)
    sim.run(until=2.0)
    assert [e["id"] for e in sim.events() if e["type"] == "fault_start"] == ["a", "b"]


def test_a_run_until_a_time_already_past_says_so():
    sim = formsim.load(CASE1)
    sim.run(until=5.0)
    with pytest.raises(ValueError, match="until = 2.0 s is before the time now, t = 5.0 s"):
        sim.run(until=2.0)
    sim.run(until=5.0)  # the time now: nothing to do, and no error
    assert sim.t == pytest.approx(5.0)
