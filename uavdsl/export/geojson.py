"""GeoJSON (RFC 7946): the fixed objects and every UAV's timed path, in one FeatureCollection.

- The base, the relays and the targets are ``Point`` features with
  ``properties`` ``{"kind": "base" | "relay" | "target", "name": ..., "grid": [x, y]}``.
- Each UAV's path is a ``LineString`` with one position per step of the plan
  (a UAV that stays repeats its position), and ``properties`` ``{"kind":
  "uav", "name", "steps": [0, 1, ...], "times_s": [...], "altitude_m",
  "level"}``: ``steps[i]`` is the step of ``coordinates[i]``. A plan of zero
  steps gives two equal positions (a LineString has at least two).
- Positions are ``[longitude, latitude]`` (RFC 7946 order), 7 decimals. The
  altitude is not a third element: RFC 7946 makes that a height above the
  ellipsoid, and the flight altitude is relative to the takeoff point.
- A path that crosses the antimeridian is cut there into a
  ``MultiLineString`` (RFC 7946 section 3.1.9); the point where it crosses
  is added to both parts, at longitude 180 and -180, and its entry in
  ``steps`` (then a list per part) is the fractional step at which it is crossed.
- The collection carries one foreign member, ``"uavdsl"``: the mission's
  name, the strategy, the origin, the cell, the step duration and the speed.
"""

from __future__ import annotations

import json
from typing import Any

from uavdsl.export.flight import Flight, FlightPlan
from uavdsl.export.geodesy import LocalTangentPlane
from uavdsl.model import Mission

__all__ = ["feature_collection", "geojson_text"]


def _position(lat: float, lon: float) -> list[float]:
    return [round(lon, 7), round(lat, 7)]


def _point(mission: Mission, plane: LocalTangentPlane, kind: str, name: str) -> dict[str, Any]:
    p = mission.position[name]
    lat, lon = plane.to_wgs84(*mission.geo.metres(p))
    return {
        "type": "Feature",
        "geometry": {"type": "Point", "coordinates": _position(lat, lon)},
        "properties": {"kind": kind, "name": name, "grid": list(p)},
    }


def _split_at_antimeridian(
    positions: list[list[float]], steps: list[float]
) -> tuple[list[list[list[float]]], list[list[float]]]:
    """Parts of a line that never cross the antimeridian, with their steps."""
    parts, part_steps = [[positions[0]]], [[steps[0]]]
    for (lon0, lat0), (lon1, lat1), s0, s1 in zip(
        positions, positions[1:], steps, steps[1:], strict=False
    ):
        if abs(lon1 - lon0) > 180:
            # Unwrap the second longitude, find where the segment meets +-180.
            east = lon0 > 0
            lon1u = lon1 + 360 if east else lon1 - 360
            edge = 180.0 if east else -180.0
            f = (edge - lon0) / (lon1u - lon0)
            lat = round(lat0 + f * (lat1 - lat0), 7)
            step = round(s0 + f * (s1 - s0), 3)
            parts[-1].append([edge, lat])
            part_steps[-1].append(step)
            parts.append([[-edge, lat]])
            part_steps.append([step])
        parts[-1].append([lon1, lat1])
        part_steps[-1].append(s1)
    return parts, part_steps


def _path(plan: FlightPlan, flight: Flight) -> dict[str, Any]:
    positions = [_position(lat, lon) for lat, lon in flight.positions]
    steps: list[float] = list(range(len(positions)))
    if len(positions) == 1:
        positions, steps = positions * 2, steps * 2
    parts, part_steps = _split_at_antimeridian(positions, steps)
    step_duration = plan.geo.step_duration
    if len(parts) == 1:
        geometry = {"type": "LineString", "coordinates": parts[0]}
        steps_property: list = part_steps[0]
        times: list = [round(s * step_duration, 3) for s in part_steps[0]]
    else:
        geometry = {"type": "MultiLineString", "coordinates": parts}
        steps_property = part_steps
        times = [[round(s * step_duration, 3) for s in ss] for ss in part_steps]
    return {
        "type": "Feature",
        "geometry": geometry,
        "properties": {
            "kind": "uav",
            "name": flight.uav,
            "steps": steps_property,
            "times_s": times,
            "altitude_m": flight.altitude,
            "level": flight.level,
        },
    }


def feature_collection(mission: Mission, plan: FlightPlan) -> dict[str, Any]:
    """The GeoJSON FeatureCollection of a mission and its flights (a JSON-ready dict)."""
    geo = plan.geo
    plane = LocalTangentPlane(geo.latitude, geo.longitude)
    features = [_point(mission, plane, "base", mission.base)]
    features += [_point(mission, plane, "relay", r) for r in mission.relays]
    features += [_point(mission, plane, "target", t) for t in mission.targets]
    features += [_path(plan, f) for f in plan.flights]
    return {
        "type": "FeatureCollection",
        "features": features,
        "uavdsl": {
            "mission": mission.name,
            "strategy": plan.strategy,
            "origin": [geo.longitude, geo.latitude],
            "cell_m": geo.cell,
            "step_duration_s": geo.step_duration,
            "speed_m_s": round(plan.speed, 2),
        },
    }


def geojson_text(mission: Mission, plan: FlightPlan) -> str:
    return json.dumps(feature_collection(mission, plan), indent=2) + "\n"
