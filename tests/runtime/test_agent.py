"""The agents: isolated from the ground truth by construction; the four reasoning functions."""

from __future__ import annotations

import ast
import gc
from pathlib import Path

import uavdsl.runtime.agent as agent_module
import uavdsl.runtime.reasoning as reasoning_module
from tests.support.missions import tiny_mission, watched_line
from uavdsl.model import Event
from uavdsl.plan import Metrics, Plan
from uavdsl.runtime.agent import Agent, brief
from uavdsl.runtime.reasoning import Reasoner
from uavdsl.runtime.truth import GroundTruth, WorldState


def _imports(module) -> set[str]:
    tree = ast.parse(Path(module.__file__).read_text())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            found.add(node.module)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
    return found


def test_the_agent_modules_never_import_the_world():
    for module in (agent_module, reasoning_module):
        assert "uavdsl.runtime.truth" not in _imports(module)
        assert "uavdsl.runtime.simulation" not in _imports(module)


def _line_mission(events=(), length=7, horizon=12):
    """A line of ``length`` locations: hb and u1 at (0, 0), r1 at (3, 0), t1 at the far end."""
    return tiny_mission(
        targets={"t1": (length - 1, 0)},
        relays={"r1": (3, 0)},
        uavs={"u1": "hb"},
        locations=[(x, 0) for x in range(length)],
        radio_range=3,
        move_range=1,
        horizon=horizon,
        events=events,
    )


def _plan(mission, paths, length):
    return Plan(mission.name, "aware", True, paths, Metrics({}, length))


def _reachable(root, depth=6):
    """Every object reachable from ``root`` through references (bounded depth)."""
    seen, frontier = {id(root): root}, [root]
    for _ in range(depth):
        nxt = []
        for obj in frontier:
            for ref in gc.get_referents(obj):
                if id(ref) not in seen and not isinstance(ref, type):
                    seen[id(ref)] = ref
                    nxt.append(ref)
        frontier = nxt
    return seen.values()


def test_the_briefing_has_no_events_and_no_mutable_mappings():
    m = _line_mission([Event(2, "fail", ("r1",))])
    b = brief(m, _plan(m, {"u1": tuple((x, 0) for x in range(7))}, 6), "u1")
    assert b.mission.events == ()
    assert not isinstance(b.mission.position, dict)
    assert not isinstance(b.mission_plan, dict)


def test_an_agent_holds_no_reference_to_the_ground_truth():
    m = _line_mission([Event(2, "fail", ("r1",))])
    world = GroundTruth(m)
    agent = Agent(brief(m, _plan(m, {"u1": tuple((x, 0) for x in range(7))}, 6), "u1"))
    for _ in range(3):
        d = agent.decide(world.observe("u1"))
        world.advance({"u1": d.move_to})
    reached = list(_reachable(agent))
    assert not any(isinstance(o, GroundTruth | WorldState) for o in reached)
    assert all(o is not m for o in reached)  # not even the mission with its events


def test_an_unexpected_loss_of_contact_is_explained_by_the_relay_breaking():
    m = _line_mission([Event(2, "fail", ("r1",))])
    path = tuple((x, 0) for x in range(7))
    world = GroundTruth(m)
    agent = Agent(brief(m, _plan(m, {"u1": path}, 6), "u1"))
    decisions = []
    for _ in range(4):
        d = agent.decide(world.observe("u1"))
        decisions.append(d)
        world.advance({"u1": d.move_to})
    assert decisions[2].unexpected == ("obs(in_contact(u1,r1),false,2)",)
    assert decisions[2].explanation == ("break(r1)",)
    assert decisions[2].replanned
    # The new plan comes back within radio range of the base: (3, 0) or nearer.
    assert (
        min(x for x, _ in decisions[2].plan[1:]) <= 3 and max(x for x, _ in decisions[2].plan) == 6
    )


def test_nothing_unexpected_means_no_explanation_and_the_plan_is_followed():
    m = _line_mission()
    path = tuple((x, 0) for x in range(7))
    world = GroundTruth(m)
    agent = Agent(brief(m, _plan(m, {"u1": path}, 6), "u1"))
    for s in range(7):
        d = agent.decide(world.observe("u1"))
        assert not d.unexpected and d.explanation is None and not d.replanned
        assert d.move_to == path[min(s + 1, 6)]
        world.advance({"u1": d.move_to})
    assert agent.report().explanations == ()


def test_goal_achieved_only_when_the_base_has_every_picture():
    m = _line_mission()
    path = tuple((x, 0) for x in range(7))
    world = GroundTruth(m)
    r = Reasoner(brief(m, _plan(m, {"u1": path}, 6), "u1").mission, "u1", {"u1": path})
    for s in range(7):
        r.observe(world.observe("u1"))
        assert r.goal_achieved(s) == (s == 6)
        r.record(s, path[s + 1] if s < 6 else None)
        world.advance({"u1": path[min(s + 1, 6)]})


def test_an_agent_that_sees_every_picture_at_the_base_is_done_without_reasoning():
    """The goal observed needs no explanation: r2 fails at the step t1 reaches the base."""
    m = tiny_mission(
        targets={"t1": (6, 0)},
        relays={"r1": (3, 0), "r2": (1, 0)},
        uavs={"u1": "hb"},
        locations=[(x, 0) for x in range(7)],
        radio_range=3,
        move_range=1,
        horizon=12,
        events=[Event(6, "fail", ("r2",))],
    )
    path = tuple((x, 0) for x in range(7))
    world = GroundTruth(m)
    agent = Agent(brief(m, _plan(m, {"u1": path}, 6), "u1"))
    for _ in range(6):
        world.advance({"u1": agent.decide(world.observe("u1")).move_to})
    seen = world.observe("u1")
    assert seen.base_pictures == frozenset({"t1"})
    assert (("in_contact", "u1", "r2"), False) in seen.fluents(
        m.radio_nodes, m.uavs, m.targets, m.base
    )
    d = agent.decide(seen)
    assert d.done and d.move_to == (6, 0)
    assert d.explanation is None and not d.unexpected
    assert [c.function for c in agent.report().calls if c.step == 6] == []
    assert agent.report().done_at == 6


def _watch(mission, steps):
    plan_paths = {"u1": ((0, 0),), "u2": tuple((x, 0) for x in range(5))}
    world = GroundTruth(mission)
    agent = Agent(brief(mission, _plan(mission, plan_paths, None), "u1"))
    out = []
    for s in range(steps):
        d = agent.decide(world.observe("u1"))
        out.append(d)
        world.advance({"u1": d.move_to, "u2": plan_paths["u2"][min(s + 1, 4)]})
    return out


def test_a_uav_that_stopped_is_preferred_to_one_that_moved_unpredictably():
    decisions = _watch(watched_line([Event(0, "abort", ("u2",))]), 2)
    # u2 should have been at (1, 0) at step 1, next to u1: it is still at the base.
    assert decisions[1].explanation == ("aborted(u2)",)


def test_a_uav_seen_where_the_plan_never_takes_it_moved_unpredictably():
    decisions = _watch(watched_line([Event(1, "divert", ("u2",), place=(0, 0))]), 3)
    explained = [d.explanation for d in decisions if d.explanation]
    assert explained and explained[0] == ("unpredictable(u2)",)


def _fly_the_line(events, steps):
    """u1 flies the line mission's plan for ``steps`` steps; its agent and its decisions."""
    m = _line_mission(events=events)
    world = GroundTruth(m)
    agent = Agent(brief(m, _plan(m, {"u1": tuple((x, 0) for x in range(7))}, 6), "u1"))
    decisions = []
    for _ in range(steps):
        decisions.append(agent.decide(world.observe("u1")))
        world.advance({"u1": decisions[-1].move_to})
    return agent, decisions


def test_a_reality_check_that_the_last_model_answers_needs_no_solver_call():
    agent, decisions = _fly_the_line((), 7)
    checks = [c for c in agent.reasoner.calls if c.function == "unexpected"]
    # The first check solves; steps 1-5 went as the model predicted; at step 6 the
    # UAV sees t1 at the base and is done without a check.
    assert len(checks) == 1 and agent.reasoner.witnessed == 5
    assert decisions[6].done and not [c for c in agent.reasoner.calls if c.step == 6]


def test_an_observation_the_last_model_did_not_predict_is_checked_by_the_solver():
    agent, decisions = _fly_the_line([Event(3, "fail", ("r1",))], 4)
    assert decisions[3].explanation == ("break(r1)",)
    assert [c.step for c in agent.reasoner.calls if c.function == "unexpected"][:2] == [0, 3]


def test_a_new_plan_that_goes_as_predicted_needs_no_reality_check_at_the_next_steps():
    agent, decisions = _fly_the_line([Event(3, "fail", ("r1",))], 8)
    assert decisions[3].replanned
    # The new plan's model (replan.lp) predicted steps 4-7 as they came: it answers
    # their reality checks, as the model of the last check does at ordinary steps.
    checks = [c.step for c in agent.reasoner.calls if c.function == "unexpected"]
    assert checks == [0, 3] and agent.reasoner.witnessed == 6
    assert [d.move_to for d in decisions[3:]] == [(4, 0), (5, 0), (6, 0), (5, 0), (4, 0)]


def test_a_history_that_contradicts_itself_is_diagnosed_without_a_second_check():
    agent, decisions = _fly_the_line([Event(3, "fail", ("r1",))], 4)
    assert decisions[3].explanation == ("break(r1)",)
    # The reality check's first call finds no model of the history: no plan check,
    # and consistent knows the answer (no second "unexpected" call); and the model of
    # the explanation lacks t1 at the base, so goal_achieved needs no call either.
    # What the agent expected at 3 is the last check's model (see below).
    at_3 = [c.function for c in agent.reasoner.calls if c.step == 3]
    assert at_3 == ["unexpected", "explain", "date", "locate", "compute_plan"]


def test_what_the_agent_expected_is_read_from_the_model_of_its_last_check():
    agent, decisions = _fly_the_line([Event(3, "fail", ("r1",))], 4)
    # The model of step 2's check predicted step 3, contact with r1 included: the
    # expectation needs no "expect" call, and names what an "expect" call named.
    assert not [c for c in agent.reasoner.calls if c.function == "expect"]
    assert decisions[3].unexpected == ("obs(in_contact(u1,r1),false,3)",)


def test_a_plan_that_fails_on_its_own_leaves_the_history_consistent_without_a_second_call():
    m = _line_mission()
    path = tuple((x, 0) for x in range(7))
    r = Reasoner(brief(m, _plan(m, {"u1": path}, 6), "u1").mission, "u1", {"u1": path})
    r.observe(GroundTruth(m).observe("u1"))
    # (5, 0) is five moves away: the plan fails ahead of now, the history is fine,
    # and the reality check's first call already said so.
    assert r.plan_holds(0, {1: (5, 0)}, None) is False
    assert r.consistent(0) is True
    assert [c.function for c in r.calls] == ["unexpected", "plan_check"]
    assert [c.status for c in r.calls] == ["sat", "unsat"]


def test_a_plan_is_checked_ahead_of_now_from_the_state_now_and_the_goal_it_promised():
    m = _line_mission()
    path = tuple((x, 0) for x in range(7))
    r = Reasoner(brief(m, _plan(m, {"u1": path}, 6), "u1").mission, "u1", {"u1": path})
    r.observe(GroundTruth(m).observe("u1"))
    plan = dict(enumerate(path))
    assert r.plan_holds(0, plan, 6) is True
    # t1 reaches the base at step 6 on this plan, not earlier: a plan that promised
    # it at 5 fails, one that stops short of t1 fails with any goal.
    fresh = Reasoner(brief(m, _plan(m, {"u1": path}, 6), "u1").mission, "u1", {"u1": path})
    fresh.observe(GroundTruth(m).observe("u1"))
    assert fresh.plan_holds(0, plan, 5) is False
    assert fresh.plan_holds(0, dict(enumerate(path[:4])), 6) is False
    assert fresh.plan_holds(0, dict(enumerate(path[:4])), None) is True


def test_the_history_is_ground_only_up_to_now_and_a_plan_looks_further():
    m = _line_mission()
    path = tuple((x, 0) for x in range(7))
    r = Reasoner(brief(m, _plan(m, {"u1": path}, 6), "u1").mission, "u1", {"u1": path}, furthest=0)
    world = GroundTruth(m)
    r.observe(world.observe("u1"))
    outcome = r.compute_plan(0)
    # Six moves are needed: the plan's own program looks further than the history,
    # which holds no step after the last observed one, whatever a check asks.
    assert outcome is not None and outcome.reaches_goal and outcome.received == {"t1": 6}
    assert r.bound == 0 and r.plan_bound >= 6
    assert r.plan_holds(0, dict(enumerate(outcome.path)), 6) is True
    assert r.bound == 0
    r.record(0, (1, 0))
    world.advance({"u1": (1, 0)})
    r.observe(world.observe("u1"))
    assert r.bound == 1


def test_the_history_reports_its_program_size_which_grows_with_the_steps_ground():
    m = _line_mission()
    path = tuple((x, 0) for x in range(7))
    agent_mission = brief(m, _plan(m, {"u1": path}, 6), "u1").mission
    r = Reasoner(agent_mission, "u1", {"u1": path}, furthest=0)
    r.observe(GroundTruth(m).observe("u1"))
    # Asked before any call, it reads nothing: clingo's statistics read that early
    # would stay empty after the first call.
    assert r.history_size() == (0, 0)
    assert r.consistent(0) is True
    variables, rules = r.history_size()
    assert variables > 0 and rules > 0
    world = GroundTruth(m)
    for s in range(3):
        r.record(s, path[s + 1])
        world.advance({"u1": path[s + 1]})
        r.observe(world.observe("u1"))
    assert r.consistent(3) is True
    more_variables, more_rules = r.history_size()
    assert more_variables > variables and more_rules > rules
    # Without reuse every call grounds a program of its own: there is no one history.
    scratch = Reasoner(agent_mission, "u1", {"u1": path}, reuse=False)
    scratch.observe(GroundTruth(m).observe("u1"))
    assert scratch.consistent(0) is True
    assert scratch.history_size() == (0, 0)


def test_a_first_plan_program_too_short_for_the_goal_stops_at_its_first_model():
    m = _line_mission(length=10, horizon=20)
    path = tuple((x, 0) for x in range(10))
    r = Reasoner(brief(m, _plan(m, {"u1": path}, 9), "u1").mission, "u1", {"u1": path}, furthest=0)
    r.observe(GroundTruth(m).observe("u1"))
    outcome = r.compute_plan(0)
    # The first program holds 6 steps and t1's picture needs 12 (9 out, 3 back into
    # r1's range): its first model leaves t1 undelivered, which settles that no plan
    # of 6 steps delivers it, so the call ends there (too-short, no optimum proven)
    # and the program ground further finds the plan, proven optimal.
    assert [(c.function, c.status) for c in r.calls] == [
        ("locate", "sat"),
        ("compute_plan", "too-short"),
        ("compute_plan", "optimum"),
    ]
    assert all(c.stopped_by is None for c in r.calls)
    assert outcome is not None and outcome.optimal and outcome.received == {"t1": 12}
    assert outcome.path == (*path, (8, 0), (7, 0), (6, 0))


def test_a_new_plan_starts_from_the_state_now_and_reports_steps_of_the_mission():
    m = _line_mission()
    path = tuple((x, 0) for x in range(7))
    r = Reasoner(brief(m, _plan(m, {"u1": path}, 6), "u1").mission, "u1", {"u1": path})
    world = GroundTruth(m)
    for s in range(3):
        r.observe(world.observe("u1"))
        if s < 2:
            r.record(s, path[s + 1])
            world.advance({"u1": path[s + 1]})
    outcome = r.compute_plan(2)
    # The plan program's step 0 is now (step 2): the path starts where u1 is,
    # and the base is predicted to receive t1 at step 6 of the mission.
    assert outcome is not None and outcome.path[0] == (2, 0) and outcome.path[-1] == (6, 0)
    assert outcome.received == {"t1": 6}
    assert [c.function for c in r.calls] == ["locate", "compute_plan"]


def test_after_an_abort_the_new_plan_does_not_count_on_the_uav_that_stopped():
    decisions = _watch(watched_line([Event(0, "abort", ("u2",))]), 2)
    assert decisions[1].explanation == ("aborted(u2)",) and decisions[1].replanned
    # u2 was to take t1 at (4, 0); it stays at the base, so u1 flies there itself.
    assert decisions[1].plan is not None and (4, 0) in decisions[1].plan
