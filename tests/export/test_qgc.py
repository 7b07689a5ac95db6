"""QGroundControl .plan files: field by field against QGroundControl's documented format.

The documented format (QGroundControl's developer guide, "Plan File Format"):
top-level ``fileType`` "Plan", ``version`` 1, ``groundStation``, ``mission``,
``geoFence`` and ``rallyPoints``; the mission object's ``version`` 2,
``firmwareType`` (MAV_AUTOPILOT), ``globalPlanAltitudeMode``, ``vehicleType``
(MAV_TYPE), ``cruiseSpeed``, ``hoverSpeed``, ``items`` (at least one) and
``plannedHomePosition`` [lat, lon, alt]; each ``SimpleItem`` with
``autoContinue``, ``command``, ``doJumpId`` (from 1), ``frame`` and seven
``params``, plus ``Altitude``, ``AltitudeMode`` and ``AMSLAltAboveTerrain``
when it has a position. Regenerate the golden files with
``UAVDSL_UPDATE_GOLDEN=1 python -m pytest tests/export/test_qgc.py``.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from uavdsl.export import plan_flights
from uavdsl.export.items import flight_items
from uavdsl.export.qgc import plan_document, plan_text

GOLDEN = Path(__file__).parent / "golden"
UPDATE = os.environ.get("UAVDSL_UPDATE_GOLDEN") == "1"


def documents(mission, plan, **options):
    flights = plan_flights(mission, plan, **options)
    return flights, [json.loads(plan_text(flights, f)) for f in flights.flights]


def test_the_top_level_is_qgroundcontrols(rendezvous, rendezvous_plan) -> None:
    for doc in documents(rendezvous, rendezvous_plan)[1]:
        assert set(doc) == {
            "fileType",
            "geoFence",
            "groundStation",
            "mission",
            "rallyPoints",
            "version",
        }
        assert doc["fileType"] == "Plan"
        assert doc["version"] == 1
        assert doc["groundStation"] == "QGroundControl"
        assert doc["geoFence"] == {"circles": [], "polygons": [], "version": 2}
        assert doc["rallyPoints"] == {"points": [], "version": 2}


def test_the_mission_object_has_every_documented_field(rendezvous, rendezvous_plan) -> None:
    flights, docs = documents(rendezvous, rendezvous_plan)
    for flight, doc in zip(flights.flights, docs, strict=True):
        mission = doc["mission"]
        assert set(mission) == {
            "cruiseSpeed",
            "firmwareType",
            "globalPlanAltitudeMode",
            "hoverSpeed",
            "items",
            "plannedHomePosition",
            "vehicleType",
            "version",
        }
        assert mission["version"] == 2
        assert mission["firmwareType"] == 12  # MAV_AUTOPILOT_PX4
        assert mission["vehicleType"] == 2  # MAV_TYPE_QUADROTOR
        assert mission["globalPlanAltitudeMode"] == 1  # relative to home
        # From the cell size and the step duration: 3 cells of 20 m per 10 s step.
        assert mission["hoverSpeed"] == mission["cruiseSpeed"] == 6
        assert mission["plannedHomePosition"] == [flight.start.latitude, flight.start.longitude, 0]


def test_every_item_is_a_simple_item_in_qgroundcontrols_shape(rendezvous, rendezvous_plan) -> None:
    flights, docs = documents(rendezvous, rendezvous_plan)
    for flight, doc in zip(flights.flights, docs, strict=True):
        items = doc["mission"]["items"]
        assert [i["doJumpId"] for i in items] == list(range(1, len(items) + 1))
        for item, expected in zip(items, flight_items(flights, flight), strict=True):
            assert item["type"] == "SimpleItem" and item["autoContinue"] is True
            assert (item["command"], item["frame"]) == (expected.command, expected.frame)
            assert len(item["params"]) == 7
            if item["frame"] == 3:  # MAV_FRAME_GLOBAL_RELATIVE_ALT: a position
                assert item["AltitudeMode"] == 1 and item["AMSLAltAboveTerrain"] is None
                assert item["Altitude"] == item["params"][6] == expected.altitude
                assert item["params"][3] is None  # NaN yaw: the autopilot's own
                assert item["params"][4:6] == [expected.latitude, expected.longitude]
            else:
                assert "Altitude" not in item


def test_the_items_are_takeoff_speed_one_waypoint_per_visit_and_the_end(
    rendezvous, rendezvous_plan
) -> None:
    flights, docs = documents(rendezvous, rendezvous_plan)
    u2 = docs[1]["mission"]["items"]
    assert [i["command"] for i in u2] == [22, 178, 16, 16, 16, 17]
    assert u2[0]["params"][4:] == [
        flights.flights[1].start.latitude,
        flights.flights[1].start.longitude,
        50,
    ]
    assert u2[1]["params"][:3] == [1, 6, -1]
    assert [i["params"][0] for i in u2[2:5]] == [0, 20, 0]  # waits 2 steps at (0, 3)


@pytest.mark.parametrize(("end", "command"), [("loiter", 17), ("land", 21), ("rtl", 20)])
def test_the_end_item(rendezvous, rendezvous_plan, end: str, command: int) -> None:
    _, docs = documents(rendezvous, rendezvous_plan, end=end)
    last = docs[0]["mission"]["items"][-1]
    assert last["command"] == command
    if end == "rtl":
        assert last["frame"] == 2 and last["params"] == [0] * 7
    else:
        assert last["params"][6] == (0 if end == "land" else 40)


def test_other_firmware_types(rendezvous, rendezvous_plan) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    doc = plan_document(flights, flights.flights[0], firmware="ardupilot")
    assert doc["mission"]["firmwareType"] == 3


@pytest.mark.parametrize("uav", ["u1", "u2"])
def test_golden_plan(rendezvous, rendezvous_plan, uav: str) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    flight = next(f for f in flights.flights if f.uav == uav)
    actual = plan_text(flights, flight)
    golden = GOLDEN / f"rendezvous_{uav}.plan"
    if UPDATE:
        golden.write_text(actual, encoding="utf-8")
    assert actual == golden.read_text(encoding="utf-8")
