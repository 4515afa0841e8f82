"""Errors are Python exceptions with the command line's words: ScenarioError carries the
`file:line:column: error: ...` lines and their Diagnostic objects; warnings are
ScenarioWarning; a run that stops is SimulationError."""
import re
import subprocess
import warnings

import pytest

import formsim
from conftest import CASE1

BAD = '[simulation]\nphysics_stepp = 0.01\n[estimation]\ngamma = "fast"\n'


def test_a_bad_file_raises_the_lines_the_command_line_prints(tmp_path, formsim_exe):
    path = tmp_path / "bad.toml"
    path.write_text(BAD)
    with pytest.raises(formsim.ScenarioError) as raised:
        formsim.load(str(path))
    cli = subprocess.run([formsim_exe, "run", str(path)], capture_output=True, text=True)
    assert cli.returncode == 2
    lines = str(raised.value).splitlines()
    assert lines == cli.stderr.splitlines()[:-1]  # the last says "3 errors, nothing was run"
    assert [str(d) for d in raised.value.diagnostics] == lines
    assert len(lines) == 3 and all(re.match(r".*bad\.toml:\d+:\d+: error: ", line) for line in lines)


def test_diagnostics_say_where_and_what():
    with pytest.raises(formsim.ScenarioError) as raised:
        formsim.loads(BAD, name="bad.toml")
    error = raised.value
    assert isinstance(error, ValueError)
    gamma = [d for d in error.diagnostics if d.key_path == "estimation.gamma"][0]
    assert (gamma.severity, gamma.file, gamma.line, gamma.column) == ("error", "bad.toml", 4, 9)
    assert gamma.message == 'expected a number, got string "fast"'
    assert str(gamma) == 'bad.toml:4:9: error: estimation.gamma: expected a number, got string "fast"'
    stepp = [d for d in error.errors if d.key_path == "simulation.physics_stepp"][0]
    assert "did you mean `physics_step`?" in stepp.message


def test_a_bad_override_is_named_as_on_the_command_line():
    with pytest.raises(formsim.ScenarioError) as raised:
        formsim.load(CASE1, overrides={"simulation.physics_step": 1e-320})
    assert str(raised.value) == ("--set simulation.physics_step=1e-320: error: simulation.physics_step: "
                                 "must be between 1e-06 and 0.1, got 1e-320")
    with pytest.raises(TypeError, match="overrides\\['estimation.gamma'\\]: a NoneType has no TOML form"):
        formsim.load(CASE1, overrides={"estimation.gamma": None})
    with pytest.raises(TypeError, match="not one string"):
        formsim.load(CASE1, overrides="estimation.gamma=3")


def test_warnings_are_scenario_warnings_at_the_callers_line():
    with pytest.warns(formsim.ScenarioWarning, match=r"case1.toml:38:15: warning: simulation.settle_time") as caught:
        formsim.load(CASE1, overrides={"simulation.duration": 5.0})
    assert caught[0].filename == __file__
    # As errors, they stop the load.
    with warnings.catch_warnings():
        warnings.simplefilter("error", formsim.ScenarioWarning)
        with pytest.raises(formsim.ScenarioWarning):
            formsim.load(CASE1, overrides={"simulation.duration": 5.0})


def test_a_state_that_stops_being_finite_raises_simulation_error_once():
    sim = formsim.load(CASE1, overrides={"estimation.gamma": 1e6})
    with pytest.raises(formsim.SimulationError, match=r"robot \d+: the .* is not a finite number at sample \d+"):
        sim.run()
    assert sim.finished and sim.sample < 1200
    assert sim.step() is False
    assert sim.events()[-1]["type"] == "non_finite"


def test_a_run_that_stops_raises_and_a_check_reports_it(tmp_path):
    with pytest.raises(formsim.SimulationError, match="not a finite number"):
        formsim.run(CASE1, out=tmp_path / "nan", overrides={"estimation.gamma": 1e6})
    # As `formsim run` leaves it: the log up to the broken sample, no summary.json.
    assert (tmp_path / "nan" / "events.jsonl").exists() and not (tmp_path / "nan" / "summary.json").exists()
    [result] = formsim.check([CASE1], overrides={"estimation.gamma": 1e6})
    assert not result.completed and not result.passed and "not a finite number" in result.error
    assert result.summary is None and result.expectations == []


def test_seeds_and_jobs_must_be_whole_numbers():
    # 1.5 used to run seed 1, and jobs=0 was taken for "one per core".
    for seeds in ([1.5], [True], [-1], ["2"]):
        with pytest.raises(ValueError, match="seeds: expected a whole number >= 0"):
            formsim.check(CASE1, seeds=seeds)
    for jobs in (0, -2, 1.5):
        with pytest.raises(ValueError, match="jobs: expected a whole number >= 1"):
            formsim.check(CASE1, seeds=[1], jobs=jobs)


def test_a_live_change_at_a_time_no_run_has_is_refused_saying_so():
    sim = formsim.load(CASE1)
    with pytest.raises(formsim.ScenarioError, match="cannot hold the reference at \\(nan, 0\\)"):
        sim.hold_reference((float("nan"), 0.0), 0.0)
    with pytest.raises(formsim.ScenarioError, match="is not a time of the run"):
        sim.inject({"kind": "robot_loss", "targets": [2]}, at=float("inf"))
    with pytest.raises(formsim.ScenarioError, match="is not a time of the run"):
        sim.inject({"kind": "robot_loss", "targets": [2]}, at=1e308)
    sim.run(until=1e19)  # past the end: runs to the end, as any later time does
    assert sim.t == pytest.approx(sim.duration)
