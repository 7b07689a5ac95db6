"""Plan sharing (``share plans``): agents tell their plans to the partners in radio contact.

The board's rules (who hears what, and when) are tested on hand-made decisions
and observations; what a told plan changes in an agent's beliefs is tested on
the paper's mission, run once with plans shared and once without.
"""

from __future__ import annotations

import json

import clingo
import pytest

from tests.runtime.conftest import bundled
from tests.support.missions import watched_line
from uavdsl.checks.lint import earliest_arrival
from uavdsl.compile.terms import name_term, point_term
from uavdsl.render.trace import parse_trace
from uavdsl.runtime.agent import Decision
from uavdsl.runtime.observation import Observation, ToldPlan
from uavdsl.runtime.reasoning import Hypothesis, Reasoner
from uavdsl.runtime.report import SimulationReport, trace_lines
from uavdsl.runtime.routes import shortest_path
from uavdsl.runtime.sharing import PlanBoard, yields_to
from uavdsl.runtime.simulation import simulate
from uavdsl.runtime.story import report_story, story
from uavdsl.runtime.truth import GroundTruth

MISSION_PLAN = {"u1": ((0, 0), (1, 0), (2, 0)), "u2": ((5, 5), (5, 4)), "u3": ((9, 9),)}
ALONE: dict[str, set[str]] = {}
"""No UAV in contact with any other as it makes its plan."""


def _observation(uav: str, step: int, contact: set[str]) -> Observation:
    return Observation(step, uav, (0, 0), True, frozenset(), frozenset(contact), (), (), None)


def test_a_partner_in_contact_hears_a_new_plan_once_and_a_partner_out_of_contact_later():
    board = PlanBoard(MISSION_PLAN)
    board.tell({"u1": Decision(3, (1, 1), replanned=True, plan=((1, 0), (1, 1)))}, ALONE)
    active = {"u1", "u2", "u3"}
    heard = board.deliver(_observation("u2", 4, {"u1"}), active)
    assert heard.told == (ToldPlan("u1", 3, ((1, 0), (1, 1))),)
    assert board.deliver(_observation("u2", 5, {"u1"}), active).told == ()
    assert board.deliver(_observation("u3", 5, set()), active).told == ()
    assert board.deliver(_observation("u3", 6, {"u1", "u2"}), active).told == heard.told


def test_a_partner_in_contact_as_a_plan_is_made_hears_it_at_once_even_out_of_contact_after():
    board = PlanBoard(MISSION_PLAN)
    plan = ((1, 0), (1, 1))
    active = {"u1", "u2", "u3"}
    # u1 plans at step 3 in contact with u2 (through the base) and not with u3.
    board.tell(
        {"u1": Decision(3, (1, 1), replanned=True, plan=plan)}, {"u1": {"hb", "u2"}, "u2": {"u1"}}
    )
    assert board.deliver(_observation("u2", 4, set()), active).told == (ToldPlan("u1", 3, plan),)
    assert board.deliver(_observation("u2", 5, {"u1"}), active).told == ()
    assert board.deliver(_observation("u3", 4, set()), active).told == ()
    assert board.deliver(_observation("u3", 5, {"u1"}), active).told == (ToldPlan("u1", 3, plan),)


def test_a_partner_met_again_hears_every_plan_it_missed_in_the_order_made():
    board = PlanBoard(MISSION_PLAN)
    first, second = ((1, 0), (1, 1)), ((1, 2), (2, 2))
    active = {"u1", "u2", "u3"}
    board.tell({"u1": Decision(3, (1, 1), replanned=True, plan=first)}, ALONE)
    assert board.deliver(_observation("u2", 4, {"u1"}), active).told == (ToldPlan("u1", 3, first),)
    board.tell({"u1": Decision(5, (2, 2), replanned=True, plan=second)}, ALONE)
    assert board.deliver(_observation("u2", 6, {"u1"}), active).told == (ToldPlan("u1", 5, second),)
    assert board.deliver(_observation("u3", 6, {"u1"}), active).told == (
        ToldPlan("u1", 3, first),
        ToldPlan("u1", 5, second),
    )


def test_nothing_is_told_before_a_new_plan_nor_by_a_uav_out_of_its_controllers_command():
    board = PlanBoard(MISSION_PLAN)
    assert board.deliver(_observation("u2", 1, {"u1"}), {"u1", "u2"}).told == ()
    board.tell({"u1": Decision(3, (1, 1), replanned=True, plan=((1, 0), (1, 1)))}, ALONE)
    assert board.deliver(_observation("u2", 4, {"u1"}), {"u2"}).told == ()  # u1 aborted


def test_a_uav_done_tells_that_it_stays_unless_its_plan_already_ends_there():
    board = PlanBoard(MISSION_PLAN)
    board.tell({"u1": Decision(2, (2, 0), done=True), "u2": Decision(2, (5, 5), done=True)}, ALONE)
    told = board.deliver(_observation("u3", 3, {"u1", "u2"}), {"u1", "u2", "u3"}).told
    # u1 is where its mission plan ends, from its last step on; u2 stops short of it.
    assert told == (ToldPlan("u2", 2, ((5, 5),)),)


UAVS = ("u1", "u2", "u3")


def test_of_two_plans_made_at_the_same_step_the_later_uav_lets_the_earlier_replan_first():
    crossing = (ToldPlan("u1", 7, ((0, 0),)),)
    assert yields_to("u2", UAVS, 7, crossing) == "u1"
    assert yields_to("u2", UAVS, 9, crossing) == "u1"  # u1 could not know u2's plan either
    assert yields_to("u1", UAVS, 7, (ToldPlan("u2", 7, ((0, 0),)),)) is None


def test_a_plan_made_knowing_the_listeners_or_on_the_mission_plan_is_replanned_for_at_once():
    assert yields_to("u2", UAVS, 5, (ToldPlan("u1", 7, ((0, 0),)),)) is None
    assert yields_to("u2", UAVS, None, (ToldPlan("u1", 7, ((0, 0),)),)) is None


def test_a_new_plan_on_the_course_already_told_is_no_news():
    board = PlanBoard(MISSION_PLAN)
    active = {"u1", "u2", "u3"}
    # The mission plan's own course, then a stay where the last plan ends: nothing to tell.
    board.tell({"u1": Decision(1, (2, 0), replanned=True, plan=((1, 0), (2, 0)))}, ALONE)
    board.tell({"u1": Decision(4, (2, 0), replanned=True, plan=((2, 0),))}, ALONE)
    assert board.deliver(_observation("u2", 5, {"u1"}), active).told == ()
    board.tell({"u1": Decision(5, (2, 1), replanned=True, plan=((2, 0), (2, 1)))}, ALONE)
    assert board.deliver(_observation("u2", 6, {"u1"}), active).told == (
        ToldPlan("u1", 5, ((2, 0), (2, 1))),
    )


def test_an_agent_whose_partners_do_not_share_refuses_a_told_plan():
    mission, plan = bundled("relay_failure")
    reasoner = Reasoner(mission, "u1", plan.paths)
    with pytest.raises(ValueError, match="plans are not shared"):
        reasoner.hear(ToldPlan("u2", 0, (mission.position["u2"],)))


def test_an_agent_expects_a_partner_where_its_told_plan_says_even_at_full_speed_from_step_0():
    # A told move is ground only to a neighbour of where the partner may be
    # (agent.lp): a plan that flies from the start to the farthest location without
    # a stop is at the edge of that domain at every step, and every move must count.
    mission, plan = bundled("relay_failure")
    start = mission.position["u2"]
    farthest = max(earliest_arrival(mission, [start]).items(), key=lambda kv: (kv[1], kv[0]))[0]
    path = shortest_path(mission.neighbours, start, farthest.__eq__)
    assert path is not None and len(path) > 10
    reasoner = Reasoner(mission, "u1", plan.paths, share_plans=True)
    reasoner.hear(ToldPlan("u2", 0, path))
    # The history as it grows to the plan's end (u1 stays at its start, observing nothing).
    reasoner._ground_to(len(path) - 1)
    last = len(path) - 1
    model = reasoner._solve("unexpected", last, reasoner._externals(last), optimize=False)
    assert model.has_model
    expected = {
        clingo.Function(
            "h", [clingo.Function("at", [name_term("u2"), point_term(p)]), clingo.Number(s)]
        )
        for s, p in enumerate(path)
    }
    assert expected <= set(model.symbols)


def _explained(told: ToldPlan, truth: tuple[tuple[int, int], ...]) -> tuple[Hypothesis, ...]:
    """The proven explanation u1 finds on the watched line once u2 has been at ``truth``
    (from step 1 on), with the plan ``told`` heard at its step: u1's last observation
    must contradict what it expected."""
    mission = watched_line()
    east = tuple((x, 0) for x in range(5))
    reasoner = Reasoner(mission, "u1", {"u1": ((0, 0),), "u2": east}, share_plans=True)
    world = GroundTruth(mission)
    now = len(truth)
    for step in range(now + 1):
        reasoner.observe(world.observe("u1"))
        if step == told.step:
            reasoner.hear(told)
        reasoner.record(step, None)
        if step < now:
            world.advance({"u2": truth[step]})
    assert reasoner.consistent(now) is False
    explanation = reasoner.explain(now)
    assert explanation is not None and explanation.optimal
    return explanation.hypotheses


def test_a_partner_that_leaves_the_plan_it_told_is_explained_as_unpredictable_since():
    # u1 watches from the base (sensing range 1) as u2 flies east along a line. At
    # step 1 u2 tells it will stay at (1, 0), but flies on: at step 2 it is not
    # there. A told plan ends whatever u2 was believed to do before it, so only an
    # onset at or after the step of the plan explains this (agent.lp hypothesizes
    # one at each step a partner told a plan, not only at step 0).
    told = ToldPlan("u2", 1, ((1, 0),))
    assert _explained(told, ((1, 0), (2, 0))) == (Hypothesis("unpredictable(u2)", 1),)


def test_a_partner_unpredictable_before_and_after_the_plan_it_told_turned_twice():
    # u2 is at (1, 0) at step 1 as planned, then back at the base at step 2, where
    # it tells it will stay; at step 3 it is at (1, 0) again. The told plan ended
    # its first turn, so a second one starts at the very step of the plan.
    told = ToldPlan("u2", 2, ((0, 0),))
    assert _explained(told, ((1, 0), (0, 0), (1, 0))) == (
        Hypothesis("unpredictable(u2)", 1),
        Hypothesis("unpredictable(u2)", 2),
    )


def test_a_partner_that_stopped_and_then_never_flew_the_plan_it_told_aborted_twice():
    # u2 stops at (1, 0) after step 1; at step 2 it tells it will fly to (2, 0), but
    # it is still at (1, 0) at step 3. Two aborts (cost 2) explain it: the told plan
    # ended the first, and the second starts at the very step of the plan. Without
    # that, the cheapest explanation had u2 move unpredictably (cost 3).
    told = ToldPlan("u2", 2, ((1, 0), (2, 0)))
    assert _explained(told, ((1, 0), (1, 0), (1, 0))) == (
        Hypothesis("aborted(u2)", 1),
        Hypothesis("aborted(u2)", 2),
    )


@pytest.fixture(scope="module")
def runs() -> dict[bool, SimulationReport]:
    mission, plan = bundled("relay_failure")
    return {shared: simulate(mission, plan, share_plans=shared) for shared in (False, True)}


def _heard(report: SimulationReport) -> list[tuple[int, str, list[dict[str, object]]]]:
    out = []
    for line in trace_lines(report):
        rec = json.loads(line)
        for uav, agent in rec.get("agents", {}).items():
            if "heard" in agent:
                out.append((rec["step"], uav, agent["heard"]))
    return out


def test_without_sharing_nothing_is_heard_and_the_report_says_so(runs):
    report = runs[False]
    assert not report.share_plans and report.to_dict()["share_plans"] is False
    assert _heard(report) == []
    assert not any(line.kind == "heard" for line in report_story(report))


def test_partners_meeting_again_hear_each_others_plans_and_the_trace_records_them(runs):
    report = runs[True]
    assert report.share_plans and report.to_dict()["share_plans"] is True
    u1_plan = report.agents["u1"].plans[0].step
    u2_plan = report.agents["u2"].plans[0].step
    heard = _heard(report)
    assert (u2_plan + 1, "u1", [{"uav": "u2", "step": u2_plan}]) in heard
    assert (u2_plan + 1, "u2", [{"uav": "u1", "step": u1_plan}]) in heard
    texts = [line.text for line in report_story(report) if line.kind == "heard"]
    assert f"u2 hears u1's plan of step {u1_plan}" in texts


def test_a_told_plan_replaces_an_explanation_and_spares_a_diagnosis(runs):
    alone, shared = runs[False], runs[True]
    # u2 had explained u1's absence by aborted(u1); u1's plan accounts for it.
    meeting = next(s for s, u, _ in _heard(shared) if u == "u2")
    again = next(e for e in shared.agents["u2"].explanations if e.step == meeting)
    assert again.hypotheses == ()
    story = [line.text for line in report_story(shared) if line.step == meeting]
    assert any(t.endswith("explains it by u1's plan alone") for t in story)
    # u1, told where u2 went and that it stays, is surprised no more after the meeting.
    assert [e.step for e in shared.agents["u1"].explanations] == [
        alone.agents["u1"].explanations[0].step
    ]
    count = {k: sum(len(a.explanations) for a in r.agents.values()) for k, r in runs.items()}
    assert count[True] < count[False]
    assert shared.success


def test_a_run_with_plans_shared_is_reproducible_byte_for_byte(runs):
    mission, plan = bundled("relay_failure")
    again = simulate(mission, plan, share_plans=True, jobs=1)
    assert list(trace_lines(again)) == list(trace_lines(runs[True]))


def test_the_replay_page_s_log_tells_the_story_of_the_command_line_word_for_word(runs):
    # The replay reads the trace back (uavdsl render): what it leaves out of an agent's
    # entry must not turn up as words ("explains it by nothing" at a step with none).
    for report in runs.values():
        trace = parse_trace("".join(line + "\n" for line in trace_lines(report)), "run.jsonl")
        plan = {u: [tuple(p) for p in path] for u, path in trace.header["plan"].items()}
        assert story(report.mission, plan, trace.steps) == report_story(report)
