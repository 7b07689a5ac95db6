"""The checks QGroundControl's own loader makes on a .plan file, restated, applied to our exports.

Restated in our words from QGroundControl's source (MissionController's
``_loadJsonMissionFileV2``, ``MissionItem::load``, ``SimpleMissionItem::load``
and ``JsonHelper::validateKeys``, where a JSON null stands for a NaN double):
these are the reasons QGroundControl would refuse a file, so an export that
passes them opens without editing. The golden exports of the bundled mission
are checked too.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from uavdsl.export import plan_flights
from uavdsl.export.qgc import plan_text

GOLDEN = Path(__file__).parent / "golden"


def is_double(value, null_ok: bool = True) -> bool:
    if value is None:
        return null_ok
    return isinstance(value, int | float) and not isinstance(value, bool)


def refusals(doc: dict) -> list[str]:
    """Why QGroundControl would refuse ``doc``; empty when it loads."""
    found = []
    if doc.get("fileType") != "Plan":
        found.append("fileType is not Plan")
    if doc.get("version") != 1:
        found.append("plan file version is not 1")
    for key in ("mission", "geoFence", "rallyPoints"):
        if not isinstance(doc.get(key), dict):
            found.append(f"{key} is not an object")
    mission = doc.get("mission") or {}
    if mission.get("version") != 2:
        found.append("mission version is not 2")
    home = mission.get("plannedHomePosition")
    if not (isinstance(home, list) and len(home) == 3 and all(is_double(v, False) for v in home)):
        found.append("plannedHomePosition is not [lat, lon, alt]")
    if not isinstance(mission.get("items"), list) or not mission["items"]:
        found.append("items is not a non-empty array")
    if not is_double(mission.get("firmwareType"), null_ok=False):
        found.append("firmwareType is missing")
    for key in ("vehicleType", "cruiseSpeed", "hoverSpeed", "globalPlanAltitudeMode"):
        if key in mission and not is_double(mission[key]):
            found.append(f"{key} is not a number")
    for i, item in enumerate(mission.get("items") or []):
        where = f"item {i + 1}"
        if item.get("type") != "SimpleItem":
            found.append(f"{where}: type is not SimpleItem")
        for key in ("frame", "command"):
            if not is_double(item.get(key), null_ok=False):
                found.append(f"{where}: {key} is not a number")
        if not isinstance(item.get("autoContinue"), bool):
            found.append(f"{where}: autoContinue is not a boolean")
        if "doJumpId" in item and not is_double(item["doJumpId"], null_ok=False):
            found.append(f"{where}: doJumpId is not a number")
        params = item.get("params")
        if not (isinstance(params, list) and len(params) == 7):
            found.append(f"{where}: params does not hold 7 values")
        elif not all(is_double(p) for p in params):
            found.append(f"{where}: a param is neither a number nor null")
        altitude_keys = ("AltitudeMode", "Altitude", "AMSLAltAboveTerrain")
        if any(k in item for k in altitude_keys) and not all(
            k in item and is_double(item[k]) for k in altitude_keys
        ):
            found.append(f"{where}: altitude keys incomplete")
    return found


def test_the_restated_rules_do_refuse_broken_files(rendezvous, rendezvous_plan) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    doc = json.loads(plan_text(flights, flights.flights[0]))
    assert refusals(doc) == []
    broken = json.loads(json.dumps(doc))
    broken["mission"]["items"][0]["params"] = broken["mission"]["items"][0]["params"][:4]
    del broken["mission"]["items"][2]["AltitudeMode"]
    broken["mission"]["plannedHomePosition"] = [47.4, 8.5]
    assert len(refusals(broken)) == 3


@pytest.mark.parametrize("end", ["loiter", "land", "rtl"])
def test_every_export_passes_qgroundcontrols_loader_checks(
    rendezvous, rendezvous_plan, end: str
) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan, end=end)
    for flight in flights.flights:
        assert refusals(json.loads(plan_text(flights, flight))) == []


@pytest.mark.parametrize("uav", ["u1", "u2"])
def test_the_bundled_missions_exports_pass_them(uav: str) -> None:
    doc = json.loads((GOLDEN / f"relay_failure_geo_{uav}.plan").read_text(encoding="utf-8"))
    assert refusals(doc) == []
