"""Schemes from Python: a scenario's scheme chosen by override, checked as the command
line checks it, and the same run from Python and from the command line."""
import json
import subprocess

import pytest

import formsim
from conftest import scenario

LEADER_LOSS = scenario("compare/leader_loss.toml")


def test_a_scheme_is_chosen_by_override_and_named_in_the_summary(tmp_path, formsim_exe):
    result = formsim.run(LEADER_LOSS, out=tmp_path / "py", overrides={"control.scheme": "leader_follower"})
    assert result.summary["scheme"] == "leader_follower"
    subprocess.run([formsim_exe, "run", LEADER_LOSS, "--set", "control.scheme=leader_follower", "--out",
                    str(tmp_path / "cli"), "--quiet", "--no-warnings"], check=True)
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert cli["digest"] == result.digest
    default = formsim.run(LEADER_LOSS)
    assert default.summary["scheme"] == "sorensen_ren" and default.digest != result.digest


def test_an_unknown_scheme_or_parameter_raises_the_located_error():
    with pytest.raises(formsim.ScenarioError, match='did you mean "leader_follower"'):
        formsim.load(LEADER_LOSS, overrides={"control.scheme": "leader_folower"})
    with pytest.raises(formsim.ScenarioError, match="must be between 0 and 1, got 3"):
        formsim.load(LEADER_LOSS, overrides={"control.scheme": "leader_follower", "control.params.feedforward": 3})


def test_a_baselines_estimate_is_the_frame_it_steers_by():
    sim = formsim.load(LEADER_LOSS, overrides={"control.scheme": "reference_broadcast", "simulation.duration": 2.0})
    sim.run()
    assert (sim.state()["estimation_error_m"] < 1e-12).all(), "every robot reads the true reference"


def test_a_schemes_own_column_is_in_the_timeseries_and_the_state(tmp_path):
    # leader_follower records whom each robot follows: the compare team's chains are
    # 1 -> 3 -> 5 and 2 -> 4 -> 6 (scenarios/compare/team.toml).
    result = formsim.run(LEADER_LOSS, out=tmp_path / "lf", overrides={"control.scheme": "leader_follower",
                                                                       "simulation.duration": 1.0})
    header = (tmp_path / "lf" / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert header[-1] == "predecessor" and header[:-1] == formsim.timeseries_columns()
    assert result.completed
    sim = formsim.load(LEADER_LOSS, overrides={"control.scheme": "leader_follower", "simulation.duration": 1.0})
    sim.run()
    state = sim.state()
    assert dict(zip(state["robot"].tolist(), state["predecessor"].tolist())) == {1: 0, 2: 0, 3: 1, 4: 2, 5: 3, 6: 4}
    default = formsim.load(LEADER_LOSS)
    default.step()
    assert "predecessor" not in default.state()
