"""Simulation.frame(): the frame `formsim run --frames` draws, pixel for pixel, when it is
asked for at the recording's frame times (here every sample: fps = 1 / T)."""
import subprocess

import numpy as np
import pytest

import formsim
from conftest import scenario

pytestmark = pytest.mark.skipif(not formsim._core._has_renderer, reason="built without the renderer")
image = pytest.importorskip("matplotlib.image")

SWITCH = scenario("faults/leader_switch.toml")


def test_frames_are_those_of_a_recording(tmp_path, formsim_exe):
    subprocess.run([formsim_exe, "run", SWITCH, "--duration", "2", "--fps", "20", "--size", "320x180",
                    "--frames", str(tmp_path / "frames"), "--out", str(tmp_path / "run"), "--quiet", "--no-warnings"],
                   check=True)
    sim = formsim.load(SWITCH, overrides={"simulation.duration": 2.0})
    drawn = []
    while sim.step():
        drawn.append(sim.frame(width=320, height=180))
    recorded = sorted((tmp_path / "frames").glob("frame_*.png"))
    assert len(drawn) == len(recorded) == 40
    for k in (0, 17, 39):
        png = (image.imread(recorded[k])[..., :3] * 255).round().astype(np.uint8)
        assert np.array_equal(drawn[k], png), recorded[k].name
    assert not np.array_equal(drawn[0], drawn[39])  # the team moved


def test_a_frame_is_an_rgb_array_of_the_size_asked():
    sim = formsim.load(SWITCH)
    sim.run(until=26.0)  # during the leader switch
    frame = sim.frame()
    assert frame.shape == (720, 1280, 3) and frame.dtype == np.uint8
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 50  # drawn, not a blank buffer
    assert sim.frame(640, 360).shape == (360, 640, 3)
    with pytest.raises(ValueError, match="expected 16x16 to 7680x4320"):
        sim.frame(8, 8)
