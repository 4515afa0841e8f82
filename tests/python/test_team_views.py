"""Looking inside a run: the graphs in effect after faults, and what each robot holds
from its neighbours (Simulation.graphs(), Simulation.messages())."""
import numpy as np

import formsim
from conftest import scenario

DROPOUT = scenario("faults/dropout_breaks_tree.toml")


def test_the_graphs_in_effect_follow_the_faults():
    sim = formsim.load(DROPOUT)
    sim.run(until=10.0)
    before = sim.graphs()
    edges = {tuple(e) for e in before["estimation"]["edges"].tolist()}
    assert {(1, 2), (1, 3)} <= edges and before["spanning_tree"]
    assert before["spectral_radius"] is not None and before["spectral_radius"] < 1.0
    a = before["estimation"]["adjacency"]
    assert a.shape == (4, 4) and a[1, 0] == 1.0 and a[0, 1] == 0.0  # a_ij: j -> i
    # From 20 s to 30 s the leader's two outgoing estimation links are down.
    sim.run(until=25.0)
    during = sim.graphs()
    assert {(1, 2), (1, 3)}.isdisjoint({tuple(e) for e in during["estimation"]["edges"].tolist()})
    assert not during["spanning_tree"] and during["cut_off"] == [2, 3, 4]
    assert len(during["control"]["edges"]) == len(before["control"]["edges"]), "the control graph is untouched"


def test_messages_say_who_sent_what_when_and_whether_it_is_fresh():
    sim = formsim.load(DROPOUT)
    sim.run(until=10.0)
    m = sim.messages()["estimation"]
    assert m["payload"].shape == (len(m["receiver"]), 6)  # (xi, xidot) of the paper's scheme
    assert m["fresh"].all() and (m["sent_at"] == sim.sample - 2).all()
    # The estimate a robot sent is its own xi at the next sample: robot 1 (the leader) to 2.
    one_to_two = np.flatnonzero((m["sender"] == 1) & (m["receiver"] == 2))[0]
    assert np.isfinite(m["payload"][one_to_two]).all()
    sim.run(until=25.0)
    held = sim.messages()["estimation"]
    cut = (held["sender"] == 1) & np.isin(held["receiver"], [2, 3])
    assert cut.any() and not held["fresh"][cut].any(), "a dropped link holds its last message"
    control = sim.messages()["control"]
    assert control["payload"].shape[1] == 2 and control["fresh"].all()
