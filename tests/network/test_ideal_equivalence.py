"""docs/network.md's property: with loss 0% and unlimited bandwidth the unreliable network
gives exactly the ideal network's results, step by step, on every bundled mission."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.runtime.conftest import bundled
from uavdsl.checks.files import load_checked
from uavdsl.model import NetworkSettings
from uavdsl.runtime.network import IdealNetwork, UnreliableNetwork
from uavdsl.runtime.simulation import simulate
from uavdsl.world.pictures import no_pictures

MISSIONS = Path(__file__).resolve().parents[2] / "missions"
BUNDLED = sorted(p.stem for p in MISSIONS.glob("*.mission"))
"""Every bundled mission, the network missions included (run here without their settings)."""


def _ideal_settings(name: str):
    """The bundled mission with its network statements (if any) replaced by the defaults."""
    m = load_checked(MISSIONS / f"{name}.mission")
    return replace(m, network=NetworkSettings(declared=True))


@pytest.mark.parametrize("name", BUNDLED)
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_every_step_of_random_motion_matches_the_ideal_network(name: str, data) -> None:
    m = _ideal_settings(name)
    ideal, unreliable = IdealNetwork(m), UnreliableNetwork(m)
    a = b = no_pictures(m)
    for step in range(data.draw(st.integers(1, 6))):
        where = {u: data.draw(st.sampled_from(m.locations)) for u in m.uavs}
        up = frozenset(n for n in m.radio_nodes if data.draw(st.integers(0, 5)) > 0)
        gift = data.draw(st.sets(st.sampled_from(m.targets)))
        holder = data.draw(st.sampled_from(m.uavs))
        a = dict(a, **{holder: a[holder] | gift})
        b = dict(b, **{holder: b[holder] | gift})
        x = ideal.exchange(step, where, up, a)
        y = unreliable.exchange(step, where, up, b)
        assert (x.links, x.groups, dict(x.holdings)) == (y.links, y.groups, dict(y.holdings))
        a, b = x.holdings, y.holdings


def _same_steps(left, right) -> None:
    assert left.metrics == right.metrics
    assert len(left.steps) == len(right.steps)
    for p, q in zip(left.steps, right.steps, strict=True):
        assert replace(p, network=None) == replace(q, network=None), p.step


@pytest.mark.parametrize("name", BUNDLED)
def test_blind_execution_matches_the_ideal_network_step_by_step(name: str) -> None:
    m, plan = bundled(name)
    lossless = _ideal_settings(name)
    ideal = simulate(m, plan, replan=False, network=IdealNetwork(m))
    unreliable = simulate(lossless, plan, replan=False, network=UnreliableNetwork(lossless))
    _same_steps(ideal, unreliable)
    assert unreliable.network is not None and unreliable.network.pictures.lost == 0


@pytest.mark.parametrize("name", ["uav_abort", "relay_repair", "blocked_corridor"])
def test_agents_behave_as_on_the_ideal_network(name: str) -> None:
    m, plan = bundled(name)
    ideal = simulate(m, plan, network=IdealNetwork(m))
    unreliable = simulate(m, plan, network=UnreliableNetwork(m))
    _same_steps(ideal, unreliable)
    assert {u: a.to_dict() for u, a in ideal.agents.items()} == {
        u: a.to_dict() for u, a in unreliable.agents.items()
    }
