"""The mission items every autopilot format shares: MAVLink commands with their params.

A UAV's flight becomes, in order: a takeoff to its altitude at its start, a
speed change to the plan's speed (without it the autopilot flies at its own
default speed and the hold times would not keep the plan's timing), one
MAV_CMD_NAV_WAYPOINT per visit with its hold time in param 1, and the end
item (loiter unlimited or land at the last location, or return to launch).
The QGC ``.plan`` and the QGC WPL 110 writers format the same items.
"""

from __future__ import annotations

from dataclasses import dataclass

from uavdsl.export.flight import Flight, FlightPlan

__all__ = [
    "MAV_CMD_NAV_WAYPOINT",
    "MAV_CMD_NAV_LOITER_UNLIM",
    "MAV_CMD_NAV_RETURN_TO_LAUNCH",
    "MAV_CMD_NAV_LAND",
    "MAV_CMD_NAV_TAKEOFF",
    "MAV_CMD_DO_CHANGE_SPEED",
    "MAV_FRAME_GLOBAL",
    "MAV_FRAME_MISSION",
    "MAV_FRAME_GLOBAL_RELATIVE_ALT",
    "Item",
    "flight_items",
]

# MAV_CMD values (MAVLink common.xml).
MAV_CMD_NAV_WAYPOINT = 16
MAV_CMD_NAV_LOITER_UNLIM = 17
MAV_CMD_NAV_RETURN_TO_LAUNCH = 20
MAV_CMD_NAV_LAND = 21
MAV_CMD_NAV_TAKEOFF = 22
MAV_CMD_DO_CHANGE_SPEED = 178

# MAV_FRAME values: altitudes are relative to the takeoff point (the home position).
MAV_FRAME_GLOBAL = 0
MAV_FRAME_MISSION = 2
MAV_FRAME_GLOBAL_RELATIVE_ALT = 3

NAN = float("nan")
"""``param4`` (yaw) of navigation items: NaN keeps the autopilot's own yaw behaviour."""


@dataclass(frozen=True)
class Item:
    """One MAVLink mission item: command, frame, params 1-4, x (lat), y (lon), z (alt)."""

    command: int
    frame: int
    params: tuple[float, float, float, float]
    latitude: float = 0.0
    longitude: float = 0.0
    altitude: float = 0.0

    @property
    def has_position(self) -> bool:
        """Whether x, y, z are a position (navigation commands other than RTL)."""
        return self.frame == MAV_FRAME_GLOBAL_RELATIVE_ALT


def flight_items(plan: FlightPlan, flight: Flight) -> tuple[Item, ...]:
    """The mission items of one UAV, in flying order (without the home position)."""
    alt = flight.altitude
    start, last = flight.start, flight.last
    rel = MAV_FRAME_GLOBAL_RELATIVE_ALT
    at_last = (last.latitude, last.longitude)
    items = [
        Item(MAV_CMD_NAV_TAKEOFF, rel, (0.0, 0.0, 0.0, NAN), start.latitude, start.longitude, alt),
        # param1 1: ground speed; param3 -1: throttle unchanged.
        Item(MAV_CMD_DO_CHANGE_SPEED, MAV_FRAME_MISSION, (1.0, round(plan.speed, 2), -1.0, 0.0)),
    ]
    items += [
        Item(MAV_CMD_NAV_WAYPOINT, rel, (v.hold, 0.0, 0.0, NAN), v.latitude, v.longitude, alt)
        for v in flight.visits
    ]
    if plan.end == "loiter":
        items.append(Item(MAV_CMD_NAV_LOITER_UNLIM, rel, (0.0, 0.0, 0.0, NAN), *at_last, alt))
    elif plan.end == "land":
        items.append(Item(MAV_CMD_NAV_LAND, rel, (0.0, 0.0, 0.0, NAN), *at_last, 0.0))
    else:
        items.append(Item(MAV_CMD_NAV_RETURN_TO_LAUNCH, MAV_FRAME_MISSION, (0.0, 0.0, 0.0, 0.0)))
    return tuple(items)
