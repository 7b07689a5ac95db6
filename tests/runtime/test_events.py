"""One bundled mission per event kind: what the agents explain, that they replan, the outcome."""

from __future__ import annotations

import pytest

from tests.runtime.conftest import bundled
from uavdsl.api import load_text
from uavdsl.runtime.simulation import simulate
from uavdsl.solve.planner import plan_mission


@pytest.fixture(scope="module")
def runs():
    """Each event mission simulated once with replanning agents and once blindly."""
    out = {}
    for name in ("relay_repair", "uav_abort", "uav_lost", "uav_divert", "blocked_corridor"):
        mission, plan = bundled(name)
        out[name] = (simulate(mission, plan), simulate(mission, plan, replan=False))
    return out


def _hypotheses(report, uav):
    return [set(e.hypotheses) for e in report.agents[uav].explanations]


def test_fail_and_repair_are_both_explained(runs):
    smart, _ = runs["relay_repair"]
    explained = _hypotheses(smart, "u1")
    assert explained[0] == {"break(r2)"}
    assert {"break(r2)", "repair(r2)"} in explained
    assert smart.agents["u1"].replans >= 1
    assert smart.success
    # r2 is back at step 5, u1 sees it at once and flies on over it: the picture
    # arrives at step 7, as the mission plan promised, not after a detour.
    [repaired] = [e for e in smart.agents["u1"].explanations if "repair(r2)" in e.hypotheses]
    assert repaired.step == 5
    assert smart.metrics.length == smart.predicted.length == 7


def test_abort_is_explained_and_the_other_uav_takes_over(runs):
    smart, blind = runs["uav_abort"]
    assert _hypotheses(smart, "u1")[0] == {"aborted(u2)"}
    assert smart.agents["u1"].replans >= 1
    assert smart.success and not blind.success


def test_an_event_is_dated_as_late_as_the_observations_allow(runs):
    smart, _ = runs["uav_abort"]
    # u1 loses sight of u2 after step 2 and learns at step 5 that it stopped; aborting
    # at 2 or at 3 explains that equally well, and the later date is the one chosen:
    # until its observations say otherwise, the agent assumes u2 flew its plan.
    # (The earlier date would have u2 halted at (3, 0), where u1 later fails to see it.)
    [explanation] = smart.agents["u1"].explanations
    assert (explanation.step, explanation.occurrences) == (5, ("o(aborted(u2),3)",))


def test_an_unpredictable_partner_is_dated_as_late_as_the_observations_allow(runs):
    smart, _ = runs["uav_divert"]
    # The diagnosis' first call hypothesizes an onset only at step 0 (agent.lp: it
    # covers every later one); the dating gives it the latest step the observations
    # allow: u1 flew its plan until step 3, where u2 last saw it on course.
    [explanation] = smart.agents["u2"].explanations
    assert (explanation.step, explanation.occurrences) == (4, ("o(unpredictable(u1),3)",))


FAILS_TWICE = """\
mission fails_twice
radio range 7
move range 3
horizon 30

base hb at (0, 0)
relay r1 at (0, 6)
relay r2 at (0, 12)
target t1 at (3, 18)
target t2 at (0, 27)
waypoints from (0, 0) to (6, 27) step 3

uav u1 at hb

at step 2: fail r2
at step 4: repair r2
at step 6: fail r2
"""


def test_every_break_of_a_relay_that_fails_twice_counts():
    # agent.lp counts a node's first break at the last step explained and every
    # further one at its own step: the second break costs as much as the first.
    mission = load_text(FAILS_TWICE, "fails_twice.mission")
    report = simulate(mission, plan_mission(mission, "aware").plan)
    last = report.agents["u1"].explanations[-1]
    assert last.step == 6
    assert last.occurrences == ("o(break(r2),1)", "o(repair(r2),3)", "o(break(r2),5)")
    assert (last.cost, last.optimal) == (3, True)


def test_a_lost_uav_is_explained_and_the_mission_still_succeeds(runs):
    smart, blind = runs["uav_lost"]
    explained = _hypotheses(smart, "u2")
    assert explained and all(any("u1" in h for h in e) for e in explained)
    assert smart.agents["u2"].replans >= 1
    assert smart.success and not blind.success


def test_a_diverted_uav_is_explained_as_unpredictable(runs):
    smart, blind = runs["uav_divert"]
    # u2 first explains u1's silence and absence by its radio and by an abort;
    # meeting it again where neither would have left it, by unpredictable(u1).
    assert _hypotheses(smart, "u2")[-1] == {"unpredictable(u1)"}
    assert smart.agents["u2"].replans >= 1
    assert smart.success and not blind.success


def test_a_refused_move_is_explained_by_a_block_and_avoided(runs):
    smart, blind = runs["blocked_corridor"]
    assert _hypotheses(smart, "u1")[0] == {"block((6,3),(9,3))"}
    assert any(s.refused == ("u1",) for s in smart.steps)
    assert smart.agents["u1"].replans >= 1
    assert smart.success and not blind.success


def test_replanning_makes_the_difference_against_blind_execution(runs):
    differences = [
        name for name, (smart, blind) in runs.items() if smart.success and not blind.success
    ]
    assert set(differences) >= {"uav_abort", "uav_lost", "uav_divert", "blocked_corridor"}
