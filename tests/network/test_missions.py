"""The bundled network missions: what the network does and how the agents deal with it.

One mission per phenomenon of docs/network.md, each against blind execution
(``--no-replan``) on the same seed.
"""

from __future__ import annotations

from functools import cache

import pytest

from tests.network.helpers import mission
from tests.runtime.conftest import bundled
from uavdsl.runtime.network import network_for
from uavdsl.runtime.simulation import simulate
from uavdsl.solve.planner import plan_mission


@cache
def _run(name: str, replan: bool, seed: int = 0):
    m, plan = bundled(name)
    return simulate(m, plan, replan=replan, seed=seed)


def _hypotheses(report) -> set[str]:
    return {h for a in report.agents.values() for e in a.explanations for h in e.hypotheses}


def _actions(report) -> set[str]:
    return {h.split("(")[0] for h in _hypotheses(report)}


def test_lossy_link_the_agent_explains_the_lost_picture_and_moves_closer() -> None:
    agents, blind = _run("net_lossy_link", True), _run("net_lossy_link", False)
    assert "lost_transfer(hb,t1)" in _hypotheses(agents)
    assert _actions(agents) == {"lost_transfer"}
    # The plan ends at (6, 0), at the full radio range; the agent delivers from (3, 0).
    assert agents.steps[-1].uavs["u1"].at == (3, 0)
    assert blind.steps[-1].uavs["u1"].at == (6, 0)
    assert agents.success and blind.success
    assert agents.metrics.length < blind.metrics.length
    assert agents.network.pictures.lost < blind.network.pictures.lost


def test_relay_chain_the_agents_wait_for_the_chain_and_blame_only_transfers() -> None:
    agents, blind = _run("net_relay_chain", True), _run("net_relay_chain", False)
    assert agents.success and blind.success
    assert agents.metrics.length > agents.predicted.length  # 3 messages per picture, 1 per step
    assert _actions(agents) == {"lost_transfer"}
    # Nothing is lost: the pictures wait for capacity in the relays, which no
    # UAV can hurry, so replanning cannot beat blind execution here.
    assert agents.network.pictures.lost == 0
    assert agents.metrics == blind.metrics


@pytest.mark.parametrize("replan", [True, False])
def test_traffic_mission_priority_beats_fifo(replan: bool) -> None:
    first, fifo = _run("net_traffic_mission", replan), _run("net_traffic_fifo", replan)
    assert first.success and fifo.success
    assert first.metrics.length < fifo.metrics.length
    assert first.metrics.staleness < fifo.metrics.staleness
    assert fifo.network.max_queue > first.network.max_queue


def test_traffic_the_agents_explain_the_waiting_pictures_as_lost_transfers() -> None:
    fifo = _run("net_traffic_fifo", True)
    assert _actions(fifo) == {"lost_transfer"}
    assert fifo.metrics == _run("net_traffic_fifo", False).metrics


def test_a_network_mission_gives_the_same_report_twice() -> None:
    m, plan = bundled("net_lossy_link")
    again = simulate(m, plan, seed=0)
    assert again.to_dict() == _run("net_lossy_link", True).to_dict()


def test_the_readme_command_shows_what_the_readme_says() -> None:
    from pathlib import Path

    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    assert "missions/net_traffic_$p.mission" in readme
    first, fifo = _run("net_traffic_mission", True), _run("net_traffic_fifo", True)
    said = (
        f"With `mission` the base has both pictures at step {first.metrics.length} "
        f"(total staleness {first.metrics.staleness}); with\n`fifo` they wait behind the "
        f"background messages until step {fifo.metrics.length} (staleness "
        f"{fifo.metrics.staleness})."
    )
    assert said in readme


# A generated mission (generator seed 2026, no. 32 of the suite without failures,
# `--network unreliable`) where both UAVs reach their targets in contact with the
# base while the first transfers are lost.
IN_CONTACT_WHILE_LOST = """mission in_contact_while_lost
radio range 6
move range 3
horizon 19
base hb at (0, 0)
relay r1 at (4, 0)
relay r2 at (5, 4)
target t1 at (2, 12)
target t2 at (5, 7)
waypoints from (0, 0) to (12, 12) step 3
uav u1 at hb
uav u2 at hb
network bandwidth 1
network loss 0% to 30%
picture size 3
traffic r1 -> hb rate 1
"""


def test_a_new_plan_starts_from_what_the_base_was_seen_to_lack() -> None:
    """At step 5 u1 stands at t1, in contact with the base, which it sees lacking both
    pictures (the transfers were lost). Its new plan must not have the base receive them
    at once by sharing in contact (the believed state is step 0 of replan.lp); when it
    did, every plan looked equally good, no plan "reached the goal", and u1 stayed put."""
    m = mission(IN_CONTACT_WHILE_LOST)
    plan = plan_mission(m, "unaware").plan
    report = simulate(m, plan, seed=1, network=network_for(m, 1, "unreliable"))
    first = report.agents["u1"].plans[0]
    assert first.step == 5
    assert first.reaches_goal
    assert first.path[1] != first.path[0]  # it moves on instead of staying at t1
    assert not any("best effort" in note for _, note in report.agents["u1"].notes)
