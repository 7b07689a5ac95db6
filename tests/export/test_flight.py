"""Plans become timed flights: holds keep the plan's timing, shared locations get separated."""

from __future__ import annotations

import math

import pytest

from tests.export.conftest import RENDEZVOUS, mission_from, plan_of
from uavdsl.export import NotGeoReferenced, plan_flights
from uavdsl.export.geodesy import LocalTangentPlane


def timeline(plan, flight) -> list[tuple[float, float]]:
    """(arrival, departure) in seconds at each visit, flying the legs at the plan's speed."""
    times, now, previous = [], 0.0, None
    for v in flight.visits:
        if previous is not None:
            now += math.dist(previous, v.point) * plan.geo.cell / plan.speed
        times.append((now, now + v.hold))
        now += v.hold
        previous = v.point
    return times


def test_the_speed_is_the_longest_move_in_one_step(rendezvous, rendezvous_plan) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    assert flights.speed == pytest.approx(3 * 20 / 10)  # 3 cells of 20 m in 10 s


def test_visits_merge_the_steps_spent_at_one_location(rendezvous, rendezvous_plan) -> None:
    u2 = plan_flights(rendezvous, rendezvous_plan).flights[1]
    assert [(v.point, v.arrive, v.leave) for v in u2.visits] == [
        ((0, 0), 0, 0),
        ((0, 3), 1, 3),
        ((3, 3), 4, 4),
    ]
    assert [v.hold for v in u2.visits] == [0.0, 20.0, 0.0]


def test_every_uav_is_where_the_plan_says_at_every_step(rendezvous, rendezvous_plan) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    T = flights.geo.step_duration
    for flight in flights.flights:
        for v, (arrival, departure) in zip(flight.visits, timeline(flights, flight), strict=True):
            # Present from the start of step `arrive` to the start of step `leave`.
            assert arrival <= v.arrive * T + 0.05
            assert departure >= v.leave * T - 0.05
            assert departure <= v.leave * T + 0.05


def test_the_rendezvous_happens_at_the_same_time(rendezvous, rendezvous_plan) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    arrivals = [timeline(flights, f)[-1][0] for f in flights.flights]
    assert all(a <= 4 * 10 + 0.05 for a in arrivals)


def test_short_moves_hold_for_the_time_they_saved() -> None:
    text = RENDEZVOUS.replace("target t2 at (0, 6)", "target t2 at (0, 6)\nwaypoint w at (1, 0)")
    mission = mission_from(text)
    plan = plan_of(mission, {"u1": ((0, 0), (1, 0), (3, 0), (6, 0)), "u2": ((0, 0),) * 4})
    u1 = plan_flights(mission, plan).flights[0]
    # 20 m at 6 m/s takes 3.3 s of a 10 s step; 40 m takes 6.7 s.
    assert [v.hold for v in u1.visits] == [0.0, 6.7, 3.3, 0.0]


def test_uavs_that_share_a_location_fly_at_different_altitudes(rendezvous, rendezvous_plan) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan, separation=15)
    assert [(f.uav, f.level, f.altitude) for f in flights.flights] == [
        ("u1", 0, 40.0),
        ("u2", 1, 55.0),
    ]
    (raised,) = flights.separated
    assert (raised.uav, raised.other, raised.point, raised.step, raised.swap) == (
        "u2",
        "u1",
        (0, 0),
        0,
        False,
    )


def test_uavs_that_swap_locations_are_separated_too() -> None:
    text = RENDEZVOUS.replace("uav u2 at hb", "uav u2 at (3, 0)")
    mission = mission_from(text)
    plan = plan_of(mission, {"u1": ((0, 0), (3, 0)), "u2": ((3, 0), (0, 0))})
    (raised,) = plan_flights(mission, plan).separated
    assert (raised.uav, raised.step, raised.swap) == ("u2", 0, True)


def test_uavs_that_never_meet_keep_the_mission_altitude() -> None:
    text = RENDEZVOUS.replace("uav u2 at hb", "uav u2 at (6, 6)")
    mission = mission_from(text)
    plan = plan_of(mission, {"u1": ((0, 0), (3, 0)), "u2": ((6, 6), (6, 3))})
    flights = plan_flights(mission, plan)
    assert flights.separated == ()
    assert {f.altitude for f in flights.flights} == {40.0}


def test_three_uavs_at_one_place_get_three_levels() -> None:
    text = RENDEZVOUS + "uav u3 at hb\n"
    mission = mission_from(text)
    plan = plan_of(mission, {u: ((0, 0), (3, 0)) for u in ("u1", "u2", "u3")})
    flights = plan_flights(mission, plan)
    assert [f.altitude for f in flights.flights] == [40.0, 50.0, 60.0]
    assert [s.uav for s in flights.separated] == ["u2", "u3"]


def test_positions_are_the_geodesy_of_the_grid(rendezvous, rendezvous_plan) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    plane = LocalTangentPlane(47.397742, 8.545594)
    for flight in flights.flights:
        for v in flight.visits:
            lat, lon = plane.to_wgs84(v.point[0] * 20.0, v.point[1] * 20.0)
            assert (v.latitude, v.longitude) == (round(lat, 7), round(lon, 7))
        assert len(flight.positions) == flights.steps + 1


def test_a_mission_without_origin_cannot_be_flown() -> None:
    text = "\n".join(
        line for line in RENDEZVOUS.splitlines() if not line.startswith(("origin", "cell"))
    )
    mission = mission_from(text + "\n")
    with pytest.raises(NotGeoReferenced):
        plan_flights(mission, plan_of(mission, {"u1": ((0, 0),), "u2": ((0, 0),)}))


def test_whole_second_holds_for_ardupilot_do_not_drift() -> None:
    text = RENDEZVOUS.replace("target t2 at (0, 6)", "target t2 at (0, 6)\nwaypoint w at (1, 0)")
    mission = mission_from(text)
    path = ((0, 0), (1, 0), (3, 0), (6, 0), (6, 3))
    plan = plan_of(mission, {"u1": path, "u2": ((0, 0),) * 5})
    flights = plan_flights(mission, plan, hold_resolution=1.0)
    u1 = flights.flights[0]
    assert [v.hold for v in u1.visits] == [0.0, 7.0, 3.0, 0.0, 0.0]
    for v, (_, departure) in zip(u1.visits, timeline(flights, u1), strict=True):
        assert abs(departure - v.leave * 10) <= 0.5
