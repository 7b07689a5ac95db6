"""A plan on the grid -> what each UAV flies: timed visits on WGS84, altitudes, holds.

This is the one place where the plan's discrete steps become seconds and
metres; the writers (:mod:`~uavdsl.export.qgc`, :mod:`~uavdsl.export.wpl`,
:mod:`~uavdsl.export.geojson`) only format a :class:`FlightPlan`.

**Visits.** A UAV's path (its location at every step ``0..steps``) is cut
into visits: one per stretch of steps at one location. Visit ``i`` is at its
location from step ``arrive`` to step ``leave`` (inclusive); the UAV flies to
the next location during step ``leave``.

**Timing.** Every UAV flies at the plan's ``speed``: the longest move of the
plan divided by the step duration, so that every move fits in one step. The
clock starts when a UAV reaches its first waypoint (its start, at its
altitude, after the takeoff). It should leave visit ``i`` at time
``leave * step_duration``; it gets there at the time it left the previous
location plus the flight time, so its hold time (param 1 of the waypoint
item) is the difference, rounded to 0.1 s (to 1 s for ArduPilot, which keeps
whole seconds). Each hold is computed from the
plan's absolute time, so rounding never accumulates. The last visit holds
until the end of the plan. This keeps the plan's synchronisation: at every
step a UAV stands where the plan says it stands, so two UAVs that the plan
makes meet (a rendezvous) are there together.

**Vertical separation.** Two UAVs conflict when they stand at the same
location at the same step, or swap locations during one step (they would
meet half-way). Conflicting UAVs fly at different levels: level ``k`` is the
mission's altitude plus ``k * separation`` metres. Levels are given greedily
in the mission's UAV order (the smallest level no conflicting UAV has taken),
so a UAV without conflicts, and the first of each group, keep the mission's
altitude. :attr:`FlightPlan.separated` says which UAVs were raised and why.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from uavdsl.export.geodesy import LocalTangentPlane
from uavdsl.model import GeoReference, Mission, Point
from uavdsl.plan import Plan

__all__ = [
    "END_ACTIONS",
    "DEFAULT_SEPARATION",
    "Visit",
    "Flight",
    "Separation",
    "FlightPlan",
    "NotGeoReferenced",
    "plan_flights",
]

END_ACTIONS = ("loiter", "land", "rtl")
"""What a UAV does after its last waypoint: loiter there, land there, or return to launch."""

DEFAULT_SEPARATION = 10.0
"""Metres between the flight levels of UAVs that share a location (``--separation``)."""


class NotGeoReferenced(ValueError):
    """The mission has no ``origin``: its grid is nowhere on Earth."""


@dataclass(frozen=True)
class Visit:
    """A stretch of steps ``arrive..leave`` at one location, and the hold time there."""

    point: Point
    latitude: float
    longitude: float
    arrive: int
    leave: int
    hold: float
    """Seconds to wait at the location after reaching it (param 1 of MAV_CMD_NAV_WAYPOINT)."""


@dataclass(frozen=True)
class Flight:
    """One UAV's flight: where it starts, its altitude, its timed visits."""

    uav: str
    level: int
    altitude: float
    """Metres above the takeoff point (the mission's altitude plus the level's offset)."""
    visits: tuple[Visit, ...]
    positions: tuple[tuple[float, float], ...]
    """Latitude and longitude at every step ``0..steps`` of the plan."""

    @property
    def start(self) -> Visit:
        return self.visits[0]

    @property
    def last(self) -> Visit:
        return self.visits[-1]


@dataclass(frozen=True)
class Separation:
    """A UAV raised to a higher level, with the first conflict that made it necessary."""

    uav: str
    level: int
    altitude: float
    other: str
    point: Point
    step: int
    swap: bool = False
    """True when the two UAVs swap locations during ``step`` rather than share one at it."""


@dataclass(frozen=True)
class FlightPlan:
    """Every UAV's flight for one plan, with the timing and altitudes they share."""

    mission: str
    strategy: str
    geo: GeoReference
    speed: float
    """Metres per second: the longest move of the plan in one step."""
    steps: int
    end: str
    separation: float
    flights: tuple[Flight, ...]
    separated: tuple[Separation, ...]


def _visits(path: tuple[Point, ...]) -> list[tuple[Point, int, int]]:
    stretches: list[tuple[Point, int, int]] = []
    for step, p in enumerate(path):
        if stretches and stretches[-1][0] == p:
            q, a, _ = stretches[-1]
            stretches[-1] = (q, a, step)
        else:
            stretches.append((p, step, step))
    return stretches


def _conflicts(mission: Mission, plan: Plan) -> dict[str, list[tuple[str, Point, int, bool]]]:
    """For each UAV, the UAVs declared before it that it conflicts with (first conflict)."""
    uavs = [u for u in mission.uavs if u in plan.paths]
    steps = plan.steps
    found: dict[str, list[tuple[str, Point, int, bool]]] = {u: [] for u in uavs}
    for j, v in enumerate(uavs):
        for u in uavs[:j]:
            for s in range(steps + 1):
                pu, pv = plan.location(u, s), plan.location(v, s)
                if pu == pv:
                    found[v].append((u, pu, s, False))
                    break
                if s < steps and plan.location(u, s + 1) == pv and plan.location(v, s + 1) == pu:
                    found[v].append((u, pu, s, True))
                    break
    return found


def _distance(a: Point, b: Point, cell: float) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1]) * cell


def plan_flights(
    mission: Mission,
    plan: Plan,
    *,
    end: str = "loiter",
    separation: float = DEFAULT_SEPARATION,
    hold_resolution: float = 0.1,
) -> FlightPlan:
    """The flights of every UAV of ``plan``; raises :class:`NotGeoReferenced` without origin.

    Hold times are rounded to ``hold_resolution`` seconds: 0.1 s by default,
    1 s for ArduPilot, which keeps a waypoint's delay in whole seconds.
    """
    geo = mission.geo
    if geo is None:
        raise NotGeoReferenced(f"mission {mission.name!r} has no `origin`")
    if end not in END_ACTIONS:
        raise ValueError(f"end must be one of {END_ACTIONS}, not {end!r}")
    if not separation > 0:
        raise ValueError(f"the separation must be greater than 0 m, not {separation}")
    plane = LocalTangentPlane(geo.latitude, geo.longitude)
    T = geo.step_duration
    uavs = [u for u in mission.uavs if u in plan.paths]
    longest = max(
        (
            _distance(a, b, geo.cell)
            for u in uavs
            for a, b in zip(plan.paths[u], plan.paths[u][1:], strict=False)
        ),
        default=0.0,
    )
    if longest == 0:  # nobody moves: any speed keeps the timing; the move range's
        longest = mission.move_range * geo.cell
    speed = longest / T
    levels: dict[str, int] = {}
    separated: list[Separation] = []
    conflicts = _conflicts(mission, plan)
    for u in uavs:
        taken = {levels[other] for other, *_ in conflicts[u]}
        level = next(k for k in range(len(uavs) + 1) if k not in taken)
        levels[u] = level
        if level:
            other, point, step, swap = conflicts[u][0]
            separated.append(
                Separation(u, level, geo.altitude + level * separation, other, point, step, swap)
            )
    at: dict[Point, tuple[float, float]] = {}

    def where(p: Point) -> tuple[float, float]:
        if p not in at:  # 7 decimals: about 1 cm, the resolution of MAVLink's int32 degrees
            lat, lon = plane.to_wgs84(*geo.metres(p))
            at[p] = (round(lat, 7), round(lon, 7))
        return at[p]

    flights = []
    steps = plan.steps
    for u in uavs:
        path = tuple(plan.location(u, s) for s in range(steps + 1))
        stretches = _visits(path)
        visits = []
        now = 0.0  # seconds since the UAV reached its first waypoint
        for i, (p, arrive, leave) in enumerate(stretches):
            if i:
                now += _distance(stretches[i - 1][0], p, geo.cell) / speed
            hold = max(0.0, round(round((leave * T - now) / hold_resolution) * hold_resolution, 3))
            now += hold
            lat, lon = where(p)
            visits.append(Visit(p, lat, lon, arrive, leave, hold))
        flights.append(
            Flight(
                uav=u,
                level=levels[u],
                altitude=geo.altitude + levels[u] * separation,
                visits=tuple(visits),
                positions=tuple(where(p) for p in path),
            )
        )
    return FlightPlan(
        mission=mission.name,
        strategy=plan.strategy,
        geo=geo,
        speed=speed,
        steps=steps,
        end=end,
        separation=separation,
        flights=tuple(flights),
        separated=tuple(separated),
    )
