"""Deterministic budgets: every reasoning call is bounded by a count of conflicts, and the
wall-clock limit is only a safety net whose firing marks the run as not reproducible."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import time

import clingo
import pytest

from tests.runtime.conftest import bundled
from uavdsl.limits import MAX_BUDGET, MAX_TIME_LIMIT
from uavdsl.runtime.agent import Agent, Decision, brief
from uavdsl.runtime.observation import Observation
from uavdsl.runtime.reasoning import (
    CONFLICT_BUDGET,
    SAFETY_NET_SECONDS,
    CallStats,
    Reasoner,
    _Result,
    safety_net,
)
from uavdsl.runtime.report import trace_lines
from uavdsl.runtime.simulation import simulate

_BUSY = "import time\nend = time.monotonic() + 120\nwhile time.monotonic() < end:\n    pass\n"
"""A busy loop that ends by itself after two minutes, should the test not stop it."""


def _bytes(report) -> str:
    return json.dumps(report.to_dict(), sort_keys=True) + "".join(trace_lines(report))


def test_the_same_mission_and_seed_give_the_same_bytes_idle_and_with_both_cores_busy():
    mission, plan = bundled("uav_lost")
    idle = simulate(mission, plan, seed=5)
    busy = [subprocess.Popen([sys.executable, "-c", _BUSY]) for _ in range(2)]
    try:
        loaded = simulate(mission, plan, seed=5)
    finally:
        for proc in busy:
            proc.kill()
            proc.wait()
    assert idle.reproducible and loaded.reproducible
    assert _bytes(idle) == _bytes(loaded)


def test_agents_reasoning_on_threads_give_the_same_bytes_as_agents_taking_turns(monkeypatch):
    mission, plan = bundled("uav_lost")
    alone = simulate(mission, plan, seed=5, jobs=1)
    threads: set[str] = set()
    decide = Agent.decide

    def recording(agent: Agent, observation: Observation) -> Decision:
        threads.add(threading.current_thread().name)
        return decide(agent, observation)

    monkeypatch.setattr(Agent, "decide", recording)
    together = simulate(mission, plan, seed=5, jobs=2)
    assert threads and all(name.startswith("uavdsl-agent") for name in threads)
    assert sum(len(a.calls) for a in together.agents.values()) > 0
    assert _bytes(alone) == _bytes(together)


def test_the_bundled_missions_never_hit_the_budget_and_every_call_counts_its_conflicts():
    mission, plan = bundled("uav_divert")
    report = simulate(mission, plan)
    calls = [c for a in report.agents.values() for c in a.calls]
    assert calls and all(c.stopped_by is None for c in calls)
    assert max(c.conflicts for c in calls) < CONFLICT_BUDGET // 10
    # The explanation's dating, its second call, needs far less still.
    dating = [c.conflicts for c in calls if c.function == "date"]
    assert dating and max(dating) < CONFLICT_BUDGET // 100
    assert report.to_dict()["reproducible"] is True
    # Each call's time holds its program's preparation, which precedes the search.
    assert all(0 < c.prepare_seconds < c.seconds for c in calls)


def test_a_tiny_budget_stops_calls_the_same_way_every_time_and_says_so():
    mission, plan = bundled("uav_divert")
    first = simulate(mission, plan, conflicts=1)
    again = simulate(mission, plan, conflicts=1)
    hits = [c for a in first.agents.values() for c in a.calls if c.stopped_by == "budget"]
    assert hits, "a budget of one conflict stops some call"
    assert first.reproducible, "a budget hit does not depend on the machine"
    assert _bytes(first) == _bytes(again)
    assert first.budget == 1 and first.to_dict()["budget"] == 1
    assert json.loads(next(iter(trace_lines(first))))["budget"] == 1
    agents = first.to_dict()["agents"]
    assert sum(a["budget_hits"] for a in agents.values()) == len(hits)
    notes = [n["note"] for a in agents.values() for n in a["notes"]]
    assert any("hit its conflict budget (1)" in n for n in notes)


def test_a_budget_below_one_conflict_is_refused():
    mission, plan = bundled("uav_divert")
    with pytest.raises(ValueError, match="at least 1 conflict"):
        simulate(mission, plan, conflicts=0)


def test_a_wall_clock_net_that_fires_marks_the_run_as_not_reproducible():
    mission, plan = bundled("uav_divert")
    report = simulate(mission, plan, time_limit=0.0)
    assert not report.reproducible
    d = report.to_dict()
    assert d["reproducible"] is False
    assert sum(a["timeouts"] for a in d["agents"].values()) > 0


@pytest.mark.parametrize(
    ("conflicts", "time_limit", "net"),
    [
        (CONFLICT_BUDGET, None, SAFETY_NET_SECONDS),
        (CONFLICT_BUDGET // 4, None, SAFETY_NET_SECONDS),
        (10 * CONFLICT_BUDGET, None, 10 * SAFETY_NET_SECONDS),
        (10 * CONFLICT_BUDGET, 5.0, 5.0),
    ],
)
def test_the_default_safety_net_widens_with_a_larger_budget_and_never_narrows(
    conflicts, time_limit, net
):
    # A net that stays at 30 s would stop first the long proofs that a larger budget
    # lets finish, and make the run not reproducible; a time limit given still rules.
    mission, plan = bundled("uav_divert")
    agent = Agent(brief(mission, plan, "u1"), conflicts=conflicts, time_limit=time_limit)
    assert agent.reasoner.time_limit == net


def test_the_safety_net_never_exceeds_the_largest_time_limit_allowed():
    assert safety_net(MAX_BUDGET) == MAX_TIME_LIMIT


_TWO_LEVELS = """
pigeon(1..8). hole(1..7).
{ in(P,H) : hole(H) } 1 :- pigeon(P).
:- in(P,H), in(Q,H), P < Q.
placed(P) :- in(P,_).
{ b }. #minimize{ 1@2 : b }.
#minimize{ 1@1,P : pigeon(P), not placed(P) }.
#show b/0.
"""
"""An optimization whose higher level is settled at once and whose lower level (eight
pigeons, seven holes) takes about 3 800 conflicts to prove: core-guided search reports
a model long before it can prove the best one optimal."""


@pytest.mark.parametrize(
    ("budget", "status", "stopped_by"),
    [(200, "budget-model", "budget"), (200_000, "optimum", None)],
)
def test_an_optimization_is_optimal_only_when_its_search_ran_to_the_end(budget, status, stopped_by):
    mission, plan = bundled("uav_divert")
    reasoner = Agent(brief(mission, plan, "u1"), conflicts=budget).reasoner
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], _TWO_LEVELS)
    ctl.ground([("base", [])])
    result = reasoner._run(ctl, "compute_plan", 0, True, time.perf_counter(), 0.0)
    assert result.has_model and result.status == status
    assert result.cost[0] == 0, "the model found settles the higher level"
    if status == "optimum":
        assert result.cost[1] == 1, "one pigeon stays out"
    call = reasoner.calls[-1]
    assert call.status == status and call.stopped_by == stopped_by
    if stopped_by:
        assert call.conflicts >= budget


def test_the_dating_of_an_explanation_has_the_whole_budget_like_every_call():
    # _TWO_LEVELS needs about 3 800 conflicts: more than a tenth of 10 000, which the
    # dating once had, and less than the whole.
    mission, plan = bundled("uav_divert")
    reasoner = Agent(brief(mission, plan, "u1"), conflicts=10_000).reasoner
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], _TWO_LEVELS)
    ctl.ground([("base", [])])
    result = reasoner._run(ctl, "date", 0, True, time.perf_counter(), 0.0)
    assert result.status == "optimum" and reasoner.calls[-1].stopped_by is None
    assert reasoner.calls[-1].conflicts > 10_000 // 10


def _first_new_plan(monkeypatch, mission, plan) -> tuple[Reasoner, int, str]:
    """A fresh reasoner of u1, the step of u1's first new plan in a simulation of
    ``mission``, and that plan's replan.lp instance."""
    made: list[tuple[int, int, str]] = []
    replan_instance = Reasoner._replan_instance

    def recording(reasoner: Reasoner, now: int, model, pessimistic: bool = True) -> str:
        instance = replan_instance(reasoner, now, model, pessimistic)
        if reasoner.uav == "u1" and pessimistic:  # a new plan's, not a plan check's
            made.append((now, reasoner.plan_bound, instance))
        return instance

    monkeypatch.setattr(Reasoner, "_replan_instance", recording)
    simulate(mission, plan)
    monkeypatch.undo()
    now, plan_bound, instance = made[0]
    reasoner = Agent(brief(mission, plan, "u1")).reasoner
    reasoner.plan_bound = plan_bound
    return reasoner, now, instance


def test_a_plan_whose_fewest_moves_take_too_long_is_made_in_two_calls_just_as_good(monkeypatch):
    """Past ``MOVES_BUDGET``, compute_plan plans again in two calls (the objectives, then the
    fewest moves among the plans with the same deliveries): no objective changes, the
    tie-break is no budget hit, and the plan has no more moves than the one-call plan."""
    mission, plan = bundled("relay_failure")
    reasoner, now, instance = _first_new_plan(monkeypatch, mission, plan)
    one, _ = reasoner._plan(instance, now, two_calls=False)
    assert one.status == "optimum" and len(reasoner.calls) == 1
    two, _ = reasoner._plan(instance, now, two_calls=True)
    assert two.status == "optimum" and len(reasoner.calls) == 3
    assert two.cost[:-1] == one.cost[:-1], "the same objectives"
    assert two.cost[-1] >= one.cost[-1], "one call proves the fewest moves over every plan"
    # A budget the one call cannot meet: compute_plan falls back, and says so in the call.
    monkeypatch.setattr("uavdsl.runtime.reasoning.MOVES_BUDGET", 1)
    reasoner.calls.clear()
    stopped, _ = reasoner._plan(instance, now, two_calls=False)
    assert stopped.status == "tie-break" and reasoner.calls[-1].stopped_by is None
    report = simulate(mission, plan)
    calls = [c for a in report.agents.values() for c in a.calls]
    assert any(c.status == "tie-break" for c in calls)
    assert report.success and report.reproducible
    assert all(c.stopped_by is None for c in calls)
    assert _bytes(simulate(mission, plan)) == _bytes(report), "the fallback is deterministic"


def test_a_plan_looked_for_further_that_the_budget_stops_empty_leaves_the_first_plan(monkeypatch):
    """When no plan within the steps ground first reaches the goal and the search further
    ahead stops at its budget before any plan, the first program's plan is used (status
    ``too-short``: not optimal) rather than none, which would send the UAV on its
    lost-link behaviour."""
    mission, plan = bundled("relay_failure")
    reasoner, now, instance = _first_new_plan(monkeypatch, mission, plan)
    reasoner.plan_bound = now + 1  # one step ahead: too short to deliver every picture
    optimize = Reasoner._optimize
    stages: list[str] = []

    def stopped_further_ahead(self, ctl, now, t0, ground, two_calls, stop_at=None):
        if stop_at is not None:  # the steps ground first
            result = optimize(self, ctl, now, t0, ground, two_calls, stop_at)
            stages.append(result.status)
            return result
        stages.append("budget")
        return _Result("budget", (), ())

    monkeypatch.setattr(Reasoner, "_optimize", stopped_further_ahead)
    r, steps = reasoner._plan(instance, now, two_calls=False)
    assert stages == ["too-short", "budget"]
    assert r.status == "too-short" and r.has_model and steps == 1
    assert reasoner.calls[-1].status == "too-short", "the first program's call, recorded"


def test_a_guided_locate_that_meets_its_budget_still_leaves_a_state_to_plan_from(monkeypatch):
    """compute_plan reads the state now from a model found with agent.lp's domain
    heuristic; when that search meets its budget before any model, a model found with
    the default heuristic serves, so the agent still plans instead of falling back on
    its lost-link behaviour."""
    mission, plan = bundled("relay_failure")
    solve = Reasoner._solve

    def guided_stops(self, function, now, want, optimize, guided=False):
        if guided:
            self.calls.append(CallStats(function, now, 0.0, "budget"))
            return _Result("budget", (), ())
        return solve(self, function, now, want, optimize, guided)

    monkeypatch.setattr(Reasoner, "_solve", guided_stops)
    report = simulate(mission, plan)
    stopped = [c for a in report.agents.values() for c in a.calls if c.status == "budget"]
    plans = [r for a in report.agents.values() for r in a.plans]
    assert stopped and {c.function for c in stopped} == {"locate"}
    assert len(plans) >= len(stopped) and not any(r.fallback for r in plans)
    assert report.success
