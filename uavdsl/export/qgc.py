"""QGroundControl ``.plan`` files: one JSON document per UAV, in QGroundControl's format.

The layout is the one QGroundControl documents for its plan files (file
version 1): ``fileType`` "Plan", ``groundStation`` "QGroundControl", a
``mission`` object (version 2) with the firmware and vehicle types, the
cruise and hover speeds, the items and the planned home position
``[latitude, longitude, altitude]``, and the ``geoFence`` (version 2) and
``rallyPoints`` (version 2) objects, present and empty. Items are
``SimpleItem``s numbered by ``doJumpId`` from 1; items with a position carry
``Altitude``, ``AltitudeMode`` 1 (relative to home) and
``AMSLAltAboveTerrain`` null, as QGroundControl writes them, and NaN params
are written as null. Keys are sorted and indented by four spaces, as
QGroundControl saves them, so the files diff cleanly.
"""

from __future__ import annotations

import json
import math
from typing import Any

from uavdsl.export.flight import Flight, FlightPlan
from uavdsl.export.items import Item, flight_items

__all__ = ["FIRMWARE_TYPES", "VEHICLE_TYPE_QUADROTOR", "plan_document", "plan_text"]

FIRMWARE_TYPES = {"px4": 12, "ardupilot": 3, "generic": 0}
"""MAV_AUTOPILOT values: MAV_AUTOPILOT_PX4, MAV_AUTOPILOT_ARDUPILOTMEGA, MAV_AUTOPILOT_GENERIC."""

VEHICLE_TYPE_QUADROTOR = 2
"""MAV_TYPE_QUADROTOR: the UAVs of the paper are multirotors."""

ALTITUDE_MODE_RELATIVE = 1
"""QGroundControl's AltitudeModeRelative: altitudes above the home position."""


def _param(value: float) -> float | int | None:
    if math.isnan(value):
        return None
    return int(value) if value == int(value) else value


def _item(item: Item, jump_id: int) -> dict[str, Any]:
    doc: dict[str, Any] = {
        "autoContinue": True,
        "command": item.command,
        "doJumpId": jump_id,
        "frame": item.frame,
        "params": [
            *(_param(p) for p in item.params),
            _param(item.latitude),
            _param(item.longitude),
            _param(item.altitude),
        ],
        "type": "SimpleItem",
    }
    if item.has_position:
        doc["AMSLAltAboveTerrain"] = None
        doc["Altitude"] = _param(item.altitude)
        doc["AltitudeMode"] = ALTITUDE_MODE_RELATIVE
    return doc


def plan_document(plan: FlightPlan, flight: Flight, firmware: str = "px4") -> dict[str, Any]:
    """The ``.plan`` document of one UAV (a JSON-ready dict)."""
    items = flight_items(plan, flight)
    speed = round(plan.speed, 2)
    start = flight.start
    return {
        "fileType": "Plan",
        "geoFence": {"circles": [], "polygons": [], "version": 2},
        "groundStation": "QGroundControl",
        "mission": {
            "cruiseSpeed": _param(speed),
            "firmwareType": FIRMWARE_TYPES[firmware],
            "globalPlanAltitudeMode": ALTITUDE_MODE_RELATIVE,
            "hoverSpeed": _param(speed),
            "items": [_item(item, i) for i, item in enumerate(items, 1)],
            # The ground's height above sea level is not known: 0 (QGroundControl
            # shows it; relative altitudes do not depend on it).
            "plannedHomePosition": [start.latitude, start.longitude, 0],
            "vehicleType": VEHICLE_TYPE_QUADROTOR,
            "version": 2,
        },
        "rallyPoints": {"points": [], "version": 2},
        "version": 1,
    }


def plan_text(plan: FlightPlan, flight: Flight, firmware: str = "px4") -> str:
    """The ``.plan`` file of one UAV, as QGroundControl formats it."""
    return json.dumps(plan_document(plan, flight, firmware), indent=4, sort_keys=True) + "\n"
