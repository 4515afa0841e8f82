"""formsim.Simulation: stepping, time, overrides, events, summary and digest, against the
pinned digests and the files of a whole run."""
import json
import threading

import pytest

import formsim
from conftest import CASE1, pinned_digest, scenario


def test_step_runs_every_sample_then_returns_false():
    sim = formsim.load(CASE1, overrides={"simulation.duration": 1.0})
    steps = 0
    while sim.step():
        steps += 1
    assert steps == 20 and sim.sample == 20
    assert sim.t == pytest.approx(1.0) and sim.finished
    assert sim.step() is False and sim.sample == 20


def test_run_until_rounds_to_a_sample_and_never_goes_back():
    sim = formsim.load(CASE1)
    assert (sim.duration, sim.period, sim.name) == (60.0, 0.05, "paper-case1")
    sim.run(until=0.52)
    assert sim.sample == 10
    with pytest.raises(ValueError, match="before the time now"):
        sim.run(until=0.1)
    assert sim.sample == 10
    sim.run(until=1e9)  # past the end: to the end
    assert sim.finished and sim.sample == 1200
    assert "paper-case1" in repr(sim) and "t = 60 s" in repr(sim)


def test_a_whole_run_gives_the_pinned_digest():
    sim = formsim.load(scenario("faults/leader_loss_two_leaders.toml"))
    sim.run()
    assert sim.digest() == pinned_digest("faults-leader-loss-two-leaders")
    assert sim.summary()["digest"] == sim.digest()


def test_stepping_sample_by_sample_equals_running_whole():
    whole = formsim.load(scenario("faults/partition.toml"))
    whole.run()
    stepped = formsim.load(scenario("faults/partition.toml"))
    while stepped.step():
        pass
    assert stepped.digest() == whole.digest() == pinned_digest("faults-partition")


def test_overrides_as_a_dict_or_as_set_strings_are_the_same():
    by_dict = formsim.load(CASE1, overrides={"estimation.gamma": 3.0, "robots.2.role": "leader",
                                             "simulation.duration": 5})
    by_list = formsim.load(CASE1, overrides=["estimation.gamma=3.0", "robots.2.role=leader", "simulation.duration=5"])
    by_dict.run()
    by_list.run()
    assert by_dict.digest() == by_list.digest()
    assert by_dict.summary()["overrides"] == ["estimation.gamma=3.0", 'robots.2.role="leader"', "simulation.duration=5"]
    assert by_dict.state()["role"][2] == "leader"


def test_a_string_override_stays_a_string():
    # Unquoted, `true` would be read as a boolean and refused as a name.
    assert formsim.load(CASE1, overrides={"scenario.name": "true"}).name == "true"
    assert formsim.load(CASE1, overrides={"scenario.name": 'say "hi"\\'}).name == 'say "hi"\\'


def test_loads_reads_text_under_a_name():
    sim = formsim.loads(CASE1.read_text(), name="mine.toml")
    sim.run()
    assert sim.digest() == pinned_digest("paper-case1")


def test_events_and_summary_are_those_of_the_files(tmp_path):
    path = scenario("faults/dropout_breaks_tree.toml")
    result = formsim.run(path, out=tmp_path)
    sim = formsim.load(path)
    sim.run()
    lines = [json.loads(line) for line in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert sim.events() == lines
    assert any(e["type"] == "fault_start" for e in lines)
    summary = json.loads((tmp_path / "summary.json").read_text())
    mine = sim.summary()
    for timing in ("wall_time_s", "realtime_factor"):
        summary.pop(timing), mine.pop(timing)
    assert mine == summary
    assert result.digest == sim.digest()


def test_one_simulation_refuses_a_second_thread():
    sim = formsim.load(CASE1, overrides={"simulation.duration": 600.0})
    runner = threading.Thread(target=sim.run)
    refused = 0
    runner.start()
    while runner.is_alive():
        try:
            sim.state()
        except RuntimeError as error:  # or "no sample has run yet", before the first
            refused += "in use by another thread" in str(error)
        assert 0 <= sim.sample <= 12000  # progress may be watched meanwhile
    runner.join()
    assert refused > 0
    assert sim.finished and sim.sample == 12000
