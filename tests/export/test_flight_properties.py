"""Properties of every export, on random plans: timing kept, shared places separated."""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.export.conftest import RENDEZVOUS, mission_from, plan_of
from uavdsl.export import plan_flights

MISSION = mission_from(RENDEZVOUS + "uav u3 at hb\n")


@st.composite
def plans(draw):
    """Random walks over the mission's neighbour graph, stays included, 0-8 steps."""
    steps = draw(st.integers(0, 8))
    paths = {}
    for u in MISSION.uavs:
        here = (
            MISSION.position[u] if draw(st.booleans()) else draw(st.sampled_from(MISSION.locations))
        )
        path = [here]
        for _ in range(steps):
            here = draw(st.sampled_from((here, *MISSION.neighbours[here])))
            path.append(here)
        paths[u] = tuple(path)
    return plan_of(MISSION, paths), draw(st.sampled_from([5.0, 10.0, 12.5]))


@settings(max_examples=120, deadline=None)
@given(plans())
def test_every_uav_is_where_the_plan_says_at_every_step(case) -> None:
    plan, separation = case
    flights = plan_flights(MISSION, plan, separation=separation)
    T = flights.geo.step_duration
    for flight in flights.flights:
        now, previous = 0.0, None
        for v in flight.visits:
            if previous is not None:
                leg = math.dist(previous, v.point) * flights.geo.cell / flights.speed
                assert leg <= T + 1e-9  # every move fits in one step
                now += leg
            assert now <= v.arrive * T + 0.05  # there in time
            assert v.hold >= 0
            now += v.hold
            assert abs(now - v.leave * T) <= 0.05  # leaves when the plan moves on
            previous = v.point


@settings(max_examples=120, deadline=None)
@given(plans())
def test_uavs_at_one_level_never_share_a_place_or_swap(case) -> None:
    plan, separation = case
    flights = plan_flights(MISSION, plan, separation=separation)
    level = {f.uav: f.level for f in flights.flights}
    for f in flights.flights:
        assert f.altitude == MISSION.geo.altitude + f.level * separation
    uavs = list(level)
    for i, u in enumerate(uavs):
        for v in uavs[i + 1 :]:
            if level[u] != level[v]:
                continue
            for s in range(plan.steps + 1):
                assert plan.location(u, s) != plan.location(v, s)
                if s < plan.steps:
                    swap = (plan.location(u, s + 1), plan.location(v, s + 1))
                    assert swap != (plan.location(v, s), plan.location(u, s))
    raised = {s.uav for s in flights.separated}
    assert raised == {u for u, k in level.items() if k > 0}
