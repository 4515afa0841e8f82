"""Long calls release the GIL, and Ctrl-C (SIGINT) interrupts them with KeyboardInterrupt.
No timing is asserted: a run that the signal did not stop fails on what it leaves (its
sample count, a summary.json), and a check would outlast the ctest's timeout."""
import os
import signal
import threading

import pytest

import formsim
from conftest import CASE1

LONG = {"simulation.duration": 3000.0}  # 60,000 samples: seconds of work


def interrupt_soon(delay=0.2):
    """SIGINT to this process from another thread, as Ctrl-C sends it."""
    timer = threading.Timer(delay, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_a_run_between_samples_and_it_goes_on_after():
    sim = formsim.load(CASE1, overrides=LONG)
    timer = interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        sim.run()
    timer.join()
    stopped_at = sim.sample
    assert 0 < stopped_at < 60000 and not sim.finished
    sim.run(until=sim.t + 1.0)
    assert sim.sample == stopped_at + 20


def test_ctrl_c_stops_a_whole_run_and_leaves_no_outputs(tmp_path):
    timer = interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        formsim.run(CASE1, out=tmp_path / "run", overrides=LONG)
    timer.join()
    # A run finished before the signal was seen would have put its files in place.
    assert not (tmp_path / "run" / "summary.json").exists()
    assert not (tmp_path / "run").exists(), "the folder it made, and left empty, is gone"


def test_ctrl_c_stops_a_check():
    timer = interrupt_soon()
    with pytest.raises(KeyboardInterrupt):
        # Half a minute a run: left to finish, the four would take the ctest past its timeout.
        formsim.check([CASE1], seeds=range(1, 5), jobs=2, overrides={"simulation.duration": 1e5})
    timer.join()


def test_another_thread_runs_python_while_a_simulation_runs():
    sim = formsim.load(CASE1, overrides={"simulation.duration": 600.0})
    worker = threading.Thread(target=sim.run)
    worker.start()
    # With the GIL held through the run, this thread could look only before and after it.
    seen = set()
    while worker.is_alive():
        seen.add(sim.sample)
    worker.join()
    assert sim.finished
    assert len(seen - {0, 12000}) > 10
