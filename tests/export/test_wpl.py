"""QGC WPL 110 files read back by a real consumer: pymavlink's waypoint loader."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from pymavlink import mavutil, mavwp

from uavdsl.export import plan_flights
from uavdsl.export.items import flight_items
from uavdsl.export.wpl import wpl_text

CMD = mavutil.mavlink


def load(tmp_path: Path, text: str) -> list:
    path = tmp_path / "u.waypoints"
    path.write_text(text, encoding="utf-8")
    loader = mavwp.MAVWPLoader()
    count = loader.load(str(path))
    assert count == loader.count()
    return [loader.wp(i) for i in range(loader.count())]


@pytest.mark.parametrize("end", ["loiter", "land", "rtl"])
def test_pymavlink_reads_back_every_item(tmp_path, rendezvous, rendezvous_plan, end) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan, end=end)
    for flight in flights.flights:
        loaded = load(tmp_path, wpl_text(flights, flight))
        items = flight_items(flights, flight)
        assert len(loaded) == 1 + len(items)  # the home position first
        home, *rest = loaded
        assert (home.seq, home.current, home.frame, home.command) == (0, 1, 0, 16)
        assert (home.x, home.y) == pytest.approx((flight.start.latitude, flight.start.longitude))
        for i, (wp, item) in enumerate(zip(rest, items, strict=True), 1):
            assert (wp.seq, wp.current, wp.autocontinue) == (i, 0, 1)
            assert (wp.command, wp.frame) == (item.command, item.frame)
            assert wp.x == pytest.approx(item.latitude, abs=1e-7)
            assert wp.y == pytest.approx(item.longitude, abs=1e-7)
            assert wp.z == pytest.approx(item.altitude)
            params = (wp.param1, wp.param2, wp.param3, wp.param4)
            for got, want in zip(params, item.params, strict=True):
                assert (math.isnan(got) and math.isnan(want)) or got == pytest.approx(want)


def test_the_waypoints_are_the_visits_with_their_hold_times(
    tmp_path, rendezvous, rendezvous_plan
) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    for flight in flights.flights:
        loaded = load(tmp_path, wpl_text(flights, flight))
        waypoints = [wp for wp in loaded[1:] if wp.command == CMD.MAV_CMD_NAV_WAYPOINT]
        assert [(wp.x, wp.y) for wp in waypoints] == [
            pytest.approx((v.latitude, v.longitude), abs=1e-7) for v in flight.visits
        ]
        assert [wp.param1 for wp in waypoints] == [v.hold for v in flight.visits]
        assert {wp.z for wp in waypoints} == {flight.altitude}
        assert {wp.frame for wp in waypoints} == {CMD.MAV_FRAME_GLOBAL_RELATIVE_ALT}


def test_the_flight_takes_off_sets_its_speed_and_ends_as_asked(
    tmp_path, rendezvous, rendezvous_plan
) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan, end="land")
    flight = flights.flights[1]
    loaded = load(tmp_path, wpl_text(flights, flight))
    takeoff, speed, *_, last = loaded[1:]
    assert takeoff.command == CMD.MAV_CMD_NAV_TAKEOFF and takeoff.z == flight.altitude == 50.0
    assert speed.command == CMD.MAV_CMD_DO_CHANGE_SPEED and speed.param2 == pytest.approx(6.0)
    assert last.command == CMD.MAV_CMD_NAV_LAND and last.z == 0
    assert (last.x, last.y) == pytest.approx((flight.last.latitude, flight.last.longitude))


def test_the_file_is_tab_separated_with_the_header_first(rendezvous, rendezvous_plan) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    lines = wpl_text(flights, flights.flights[0]).splitlines()
    assert lines[0] == "QGC WPL 110"
    assert all(len(line.split("\t")) == 12 for line in lines[1:])
