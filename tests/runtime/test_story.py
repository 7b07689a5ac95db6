"""The story of a simulation in words (uavdsl.runtime.story): names, observations, folding."""

from __future__ import annotations

from dataclasses import dataclass

from tests.render.conftest import paper_mission
from tests.render.tracebuilder import build_trace
from uavdsl.api import load_text
from uavdsl.runtime.story import StoryLine, _pictures, name_list, noticed_text, story

ORDER = ("hb", "r1", "r2", "r3", "r4", "r5", "r6", "r7", "r10", "u1", "u2")


def test_runs_of_three_or_more_numbered_names_are_compressed():
    assert name_list(["r7", "hb", "r1", "r2", "r3", "r4", "r5", "r6"], ORDER) == "hb and r1-r7"
    assert name_list(["r1", "r2"], ORDER) == "r1 and r2"
    assert name_list(["r5", "r6", "r7", "u2", "hb"], ORDER) == "hb, r5-r7 and u2"


def test_names_outside_the_order_sort_naturally():
    assert name_list(["x10", "x9", "x2"]) == "x2, x9 and x10"


def test_lost_contacts_and_missing_uavs_in_words():
    m = paper_mission()
    obs = [f"obs(in_contact(u1,{n}),false,18)" for n in ("hb", "r1", "r2", "r3", "u2")]
    obs.append("obs(at(u2,(18,18)),false,18)")
    assert noticed_text(m, "u1", obs) == (
        "lost contact with hb, r1-r3 and u2 and does not see u2 at (18, 18)"
    )


def test_a_uav_seen_elsewhere_and_the_base_s_pictures_in_words():
    m = paper_mission()
    obs = ["obs(at(u2,(15,21)),true,19)", "obs(at(u2,(15,18)),false,19)", "obs(has(hb,t3),true,19)"]
    assert noticed_text(m, "u1", obs) == (
        "sees u2 at (15, 21), not at (15, 18) and learns that hb has t3"
    )


def test_pictures_are_told_once_per_holder_and_kind_its_own_first():
    m = paper_mission()
    obs = [
        "obs(has(hb,t2),true,24)",
        "obs(has(u1,t3),true,24)",
        "obs(has(hb,t3),false,24)",
        "obs(has(u1,t1),true,24)",
        "obs(has(hb,t1),true,24)",
        "obs(has(u1,t2),false,24)",
    ]
    assert noticed_text(m, "u1", obs) == (
        "holds t1 and t3, lacks t2, learns that hb has t1 and t2 and learns that hb lacks t3"
    )
    every = [f"obs(has(u2,{t}),true,9)" for t in ("t3", "t1", "t2")]
    assert noticed_text(m, "u2", every) == "holds t1-t3"


def test_the_same_lost_contacts_again_are_not_news():
    m = paper_mission()
    obs = ["obs(in_contact(u1,hb),false,9)", "obs(at(u2,(3,3)),true,9)"]
    assert noticed_text(m, "u1", obs, known=frozenset({"hb"})) == "sees u2 at (3, 3)"


def test_the_same_pictures_from_the_same_givers_to_several_uavs_are_one_handover():
    m = load_text(
        "mission handovers\nmove range 3\nradio range 6\nsensing range 2\nhorizon 4\n"
        "base hb at (0, 0)\ntarget t1 at (3, 0)\ntarget t2 at (0, 3)\n"
        "waypoints from (0, 0) to (3, 3) step 3\n"
        + "".join(f"uav {u} at hb\n" for u in ("u1", "u2", "u3", "u4"))
    )

    def rec(step: int, pictures: dict[str, list[str]]) -> dict:
        return {
            "step": step,
            "uavs": {u: {"at": [3, 3], "pictures": pictures[u]} for u in m.uavs},
            "contact": [["u1", "u2", "u3", "u4"], ["hb"]],
            "base_pictures": [],
            "received": {},
        }

    before = rec(4, {"u1": ["t1"], "u2": ["t2"], "u3": ["t2"], "u4": []})
    after = rec(5, {u: ["t1", "t2"] for u in m.uavs})
    assert [line.text for line in _pictures(m, after, before)] == [
        "u2 and u3 pass t2 to u1 and u4",  # told where u1's gift would have been
        "u1 passes t1 to u2-u4",
    ]


def _paper_story() -> tuple[StoryLine, ...]:
    m = paper_mission()
    u1 = [(0, 0), (3, 3), (6, 6), (9, 9), (12, 12), (12, 15), (12, 18), (12, 21)]
    u2 = [(0, 0), (3, 3), (6, 6), (9, 9), (9, 12), (9, 12), (9, 12), (9, 12)]
    agents = {
        6: {
            "u2": {
                "unexpected": ["obs(in_contact(u2,hb),false,6)", "obs(in_contact(u2,r1),false,6)"],
                "explanation": ["break(r7)", "break(r5)", "break(r6)"],
                "replanned": True,
                "plan": [[9, 12], [9, 9], [6, 6]],
            }
        }
    }
    lines = build_trace(
        m, {"u1": u1, "u2": u2}, steps=8, failures={6: ["r5", "r6", "r7"]}, agents=agents
    )
    return story(m, lines[0]["plan"], lines[1:-1])


def test_quiet_steps_fold_into_one_line():
    quiet = [line for line in _paper_story() if line.kind == "quiet"]
    assert quiet[0].steps == "steps 0-5"
    assert quiet[0].text == "u1 flies hb -> (12, 15), u2 flies hb -> r5"
    assert quiet[-1].text.endswith("u2 holds at r5")


def test_the_explanation_is_told_in_canonical_order_and_the_event_at_its_step():
    lines = _paper_story()
    at6 = [(line.kind, line.text) for line in lines if line.step == 6]
    assert ("event", "relays r5-r7 fail") in at6
    assert ("unexpected", "u2 lost contact with hb and r1") in at6
    assert ("explanation", "u2 explains it by break(r5), break(r6), break(r7)") in at6
    assert ("replanned", "u2 replans: to r3") in at6


def test_a_new_plan_keeps_its_full_path_for_verbose_output():
    (replan,) = [line for line in _paper_story() if line.kind == "replanned"]
    assert replan.details == ("r5 -> (9, 9) -> r3",)


@dataclass(frozen=True)
class _Call:
    function: str
    step: int
    status: str


def _story_with(note: str | None = None, calls=None) -> list[tuple[str, str]]:
    m = paper_mission()
    path = [(0, 0), (3, 3), (6, 6)]
    agents = {1: {"u1": {"note": note, "replanned": True, "plan": [[3, 3], [0, 0]]}}}
    lines = build_trace(m, {"u1": path, "u2": path}, steps=2, agents=agents if note else None)
    told = story(m, lines[0]["plan"], lines[1:-1], calls)
    return [(line.kind, line.text) for line in told]


def test_a_lost_link_is_told_at_its_step_without_the_path_home_as_a_plan():
    told = _story_with("no plan found; lost link: returns to the base")
    assert ("lost-link", "u1 finds no plan: it lost its link, returning to hb") in told
    assert not [t for k, t in told if k == "replanned"]
    told = _story_with("its radio is down; lost link: holds where it is")
    assert ("lost-link", "u1's radio is down: it lost its link, holding where it is") in told


def test_a_call_stopped_by_its_budget_or_the_wall_clock_is_told_at_its_step():
    calls = {"u1": [_Call("compute_plan", 1, "budget-model"), _Call("explain", 2, "timeout")]}
    told = _story_with(calls=calls)
    assert (
        "stopped",
        "u1's replanning stopped at its budget, with the best answer found so far",
    ) in told
    assert (
        "stopped",
        "u1's explanation stopped at its wall-clock limit (not reproducible)",
    ) in told


def test_a_plan_program_that_looked_further_is_not_told_as_stopped():
    # A too-short first program ends at its first model by design (the plan is then
    # looked for further ahead): no limit stopped it, so the story says nothing.
    calls = {"u1": [_Call("compute_plan", 1, "too-short"), _Call("compute_plan", 1, "optimum")]}
    assert not [t for k, t in _story_with(calls=calls) if k == "stopped"]


def test_a_uav_s_radio_coming_back_is_one_line():
    told = _story_with("its radio works again; replanning")
    assert ("note", "u1's radio works again: it replans") in told


def test_a_failing_uav_is_its_radio():
    from uavdsl.runtime.story import _event_text

    m = paper_mission()
    assert _event_text(m, {"kind": "fail", "subjects": ["u1"]}) == "u1's radio fails"
    assert (
        _event_text(m, {"kind": "fail", "subjects": ["u2", "u1"]}) == "the radios of u1 and u2 fail"
    )
    assert _event_text(m, {"kind": "repair", "subjects": ["r5"]}) == "relay r5 is repaired"


def _waiting_story(third_has_event: bool = False) -> tuple[StoryLine, ...]:
    """u2 stands still at steps 6-9, told at each one that hb lacks its picture, and
    explains it by one more step of lost transfers each time."""
    m = paper_mission()
    u1 = [(0, 0), (3, 3), (6, 6), (9, 9), (12, 12), (12, 15), (12, 18), (12, 21), (12, 21)]
    u2 = [(0, 0), (3, 3), (6, 6), (9, 9), (9, 12), (9, 12), (9, 12), (9, 12), (9, 12)]
    agents = {
        s: {
            "u2": {
                "unexpected": [f"obs(has(hb,t1),false,{s})"],
                "explanation": ["lost_transfer(hb,t1)"] * (s - 5),
                "replanned": True,
                "plan": [[9, 12]],
            }
        }
        for s in (6, 7, 8)
    }
    failures = {7: ["r5"]} if third_has_event else {}
    lines = build_trace(m, {"u1": u1, "u2": u2}, steps=9, failures=failures, agents=agents)
    return story(m, lines[0]["plan"], lines[1:-1])


def test_an_agent_telling_the_same_again_is_folded_into_one_line():
    lines = _waiting_story()
    told = [line for line in lines if line.who == "u2"]
    assert [line.kind for line in told] == ["unexpected", "explanation", "replanned", "repeated"]
    assert told[1].text == "u2 explains it by lost_transfer(hb,t1)"
    repeated = told[-1]
    assert (repeated.step, repeated.last) == (7, 8)
    # The latest span of the lost transfers is the one told.
    assert repeated.text == (
        "u2, steps 7-8, again at every step: learns that hb lacks t1; "
        "explains it by lost_transfer(hb,t1) at 3 steps; replans: stays at r5"
    )
    assert not [line for line in lines if line.kind == "step" and line.step in (7, 8)]


def test_a_step_with_news_of_its_own_is_told_in_full():
    lines = _waiting_story(third_has_event=True)
    at7 = [line.kind for line in lines if line.step == 7]
    assert "event" in at7 and "explanation" in at7
    assert [line.kind for line in lines if line.who == "u2"].count("explanation") == 2


def test_plans_heard_are_told_grouped_by_teller_and_can_stand_for_an_explanation():
    m = paper_mission()
    path = [(0, 0), (3, 3), (6, 6), (6, 6), (6, 6)]
    agents = {
        1: {"u1": {"replanned": True, "plan": [[3, 3], [6, 6]]}},
        2: {"u1": {"replanned": True, "plan": [[6, 6], [9, 9]]}},
        3: {
            "u1": {"note": "goal achieved as far as it knows: stays"},
            "u2": {"heard": [{"uav": "u1", "step": 1}, {"uav": "u1", "step": 2}]},
        },
        4: {
            "u2": {
                "heard": [{"uav": "u1", "step": 3}],
                "unexpected": ["obs(at(u1,(6,6)),true,4)"],
                "explanation": [],
            }
        },
    }
    lines = build_trace(m, {"u1": path, "u2": path}, steps=4, agents=agents)
    told = [(line.step, line.kind, line.text) for line in story(m, lines[0]["plan"], lines[1:-1])]
    assert (3, "heard", "u2 hears u1's plans of steps 1 and 2") in told
    assert (4, "heard", "u2 hears that u1 stays at r3") in told
    assert (4, "explanation", "u2 explains it by u1's plan alone") in told
