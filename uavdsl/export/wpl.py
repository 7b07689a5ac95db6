"""QGC WPL 110 files: the plain-text waypoint format of QGroundControl, ArduPilot and PX4 tools.

The first line is ``QGC WPL 110``; each further line is one mission item,
tab-separated: index, current (1 for the first line), frame, command, param
1-4, latitude, longitude, altitude, autocontinue. Line 0 is the home
position (MAV_CMD_NAV_WAYPOINT in the absolute frame, altitude 0 because the
ground's height is not known), as ArduPilot's tools expect; the lines after
it are the same items as the ``.plan`` file's. NaN params are written
``nan``.
"""

from __future__ import annotations

import math

from uavdsl.export.flight import Flight, FlightPlan
from uavdsl.export.items import MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL, Item, flight_items

__all__ = ["HEADER", "wpl_text"]

HEADER = "QGC WPL 110"


def _number(value: float) -> str:
    if math.isnan(value):
        return "nan"
    if value == int(value):
        return str(int(value))
    return repr(value)


def _line(index: int, item: Item) -> str:
    fields = [
        str(index),
        "1" if index == 0 else "0",
        str(item.frame),
        str(item.command),
        *(_number(p) for p in item.params),
        f"{item.latitude:.7f}",
        f"{item.longitude:.7f}",
        _number(item.altitude),
        "1",
    ]
    return "\t".join(fields)


def wpl_text(plan: FlightPlan, flight: Flight) -> str:
    """The QGC WPL 110 file of one UAV."""
    start = flight.start
    at_start = (start.latitude, start.longitude)
    home = Item(MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL, (0.0, 0.0, 0.0, 0.0), *at_start)
    items = (home, *flight_items(plan, flight))
    return "\n".join([HEADER, *(_line(i, item) for i, item in enumerate(items))]) + "\n"
