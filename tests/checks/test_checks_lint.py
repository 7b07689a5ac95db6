"""Lint warnings, and the soundness of the delivery bound against exhaustive search."""

from __future__ import annotations

import random

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.support.exhaustive import best_plan
from tests.support.missions import tiny_mission
from uavdsl.checks.lint import (
    base_contact_locations,
    delivery_bounds,
    delivery_lower_bound,
    earliest_arrival,
    lint,
)
from uavdsl.checks.resolve import check
from uavdsl.diagnostics import Severity
from uavdsl.grammar.loader import load_text
from uavdsl.model import Mission
from uavdsl.world.metrics import evaluate

HEAD = "mission m\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\n"


def mission(text: str) -> Mission:
    result = check(load_text(text, "m.mission"))
    assert result.mission is not None, result.diagnostics
    return result.mission


def warnings(text: str) -> list[tuple[str, int]]:
    return [(d.code, d.span.line) for d in lint(mission(text))]


def test_a_clean_mission_has_no_warning() -> None:
    assert warnings(HEAD + "uav u1 at hb\n") == []


def test_every_lint_diagnostic_is_a_warning_at_a_declaration() -> None:
    text = HEAD + "uav u1 at hb\nrelay r1 at (40, 40)\ntarget t2 at (3, 0)\nwaypoint w at (9, 9)\n"
    diags = lint(mission(text))
    assert [d.code for d in diags] == ["W102", "W103", "W105"]
    assert all(d.severity is Severity.WARNING for d in diags)
    assert [(d.span.line, d.span.column) for d in diags] == [(7, 7), (8, 8), (9, 10)]


def test_a_colocated_warning_notes_the_object_declared_first() -> None:
    (d,) = lint(mission(HEAD + "uav u1 at hb\nrelay r1 at t1\n"))
    assert d.notes[0][0] == "`t1` is declared here" and d.notes[0][1].line == 5


def test_earliest_arrival_counts_moves_from_the_nearest_start() -> None:
    m = mission(HEAD + "uav u1 at hb\nwaypoints from (0, 0) to (9, 0) step 3\nuav u2 at (9, 0)\n")
    assert earliest_arrival(m, [(0, 0), (9, 0)]) == {(0, 0): 0, (3, 0): 1, (6, 0): 1, (9, 0): 0}


def test_base_contact_locations_extend_through_linked_relays() -> None:
    text = HEAD + "uav u1 at hb\nwaypoints from (0, 0) to (0, 21) step 3\nrelay r1 at (0, 7)\n"
    near = base_contact_locations(mission(text))
    assert max(y for _, y in near) == 12 and (0, 15) not in near


def test_the_bound_with_one_uav_includes_the_flight_back_into_range() -> None:
    text = HEAD + "uav u1 at hb\ntarget t2 at (12, 0)\nwaypoints from (6, 0) to (9, 0) step 3\n"
    assert delivery_lower_bound(mission(text), "t2") == 4 + 2


def test_the_bound_with_two_uavs_allows_a_bridge() -> None:
    text = HEAD + "uav u1 at hb\nuav u2 at hb\ntarget t2 at (12, 0)\n"
    text += "waypoints from (6, 0) to (9, 0) step 3\n"
    assert delivery_lower_bound(mission(text), "t2") == 4


def test_an_unreachable_target_has_no_bound_and_one_warning() -> None:
    m = mission(HEAD + "uav u1 at hb\ntarget t2 at (30, 30)\nhorizon 3\n")
    assert delivery_bounds(m).taken.keys() == {"t1"}
    assert [d.code for d in lint(m)] == ["W101"]


# -- soundness: the bound never exceeds what a real plan achieves ------------------------

GRID = [(x, y) for x in (0, 3, 6, 9) for y in (0, 3)]


@st.composite
def tiny_missions(draw) -> Mission:
    points = draw(st.lists(st.sampled_from(GRID), min_size=3, max_size=6, unique=True))
    base, t1, *rest = points
    targets = {"t1": t1}
    if rest and draw(st.booleans()):
        targets["t2"] = rest.pop()
    relays = {f"r{i}": p for i, p in enumerate(rest[: draw(st.integers(0, 1))])}
    uavs = {f"u{i}": draw(st.sampled_from(points)) for i in range(draw(st.integers(1, 2)))}
    return tiny_mission(
        base=base,
        targets=targets,
        relays=relays,
        uavs=uavs,
        locations=points,
        radio_range=draw(st.integers(2, 5)),
        move_range=3,
        horizon=draw(st.integers(1, 5)),
    )


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tiny_missions())
def test_the_delivery_bound_is_below_the_optimal_plans_delivery(m: Mission) -> None:
    bounds = delivery_bounds(m)
    best = best_plan(m, "aware")
    codes = {d.code for d in lint(m)}
    if best is None:
        return
    assert not codes & {"W101", "W104"}
    for t in m.targets:
        assert bounds.received[t] <= best.metrics.targets[t].received


@settings(max_examples=60, deadline=None)
@given(tiny_missions(), st.integers(0, 2**32))
def test_the_delivery_bound_holds_for_random_walks(m: Mission, seed: int) -> None:
    rng = random.Random(seed)
    paths = {}
    for u in m.uavs:
        path = [m.position[u]]
        for _ in range(m.horizon):
            path.append(rng.choice((path[-1], *m.neighbours[path[-1]])))
        paths[u] = path
    metrics = evaluate(m, paths, "aware", stop_at_goal=False).metrics
    bounds = delivery_bounds(m)
    for t, tm in metrics.targets.items():
        if tm.taken is not None:
            assert bounds.taken[t] <= tm.taken
        if tm.received is not None:
            assert bounds.received[t] <= tm.received
