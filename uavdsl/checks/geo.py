"""The geo-reference statements (docs/export.md): checks, defaults and lint warnings.

``origin LAT, LON``, ``cell N m``, ``altitude N m`` and ``step duration N s``
place the grid on Earth. :func:`geo_reference` turns them into the mission's
:class:`~uavdsl.model.GeoReference` (None without ``origin``) and reports
every problem with a stable code (E206 for a repetition, E801-E805 for the
rest). :func:`geo_lint` is the lint part (W801-W803). None of it changes what
the planner sees: a mission compiles to the same ASP with or without them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from uavdsl.checks.once import first_of_each
from uavdsl.diagnostics import Diagnostic, Severity, Span
from uavdsl.grammar.ast import (
    GEO_STATEMENTS,
    AltitudeDecl,
    CellDecl,
    Name,
    OriginDecl,
    Real,
    Statement,
    StepDurationDecl,
)
from uavdsl.model import GeoReference, Mission

__all__ = [
    "DEFAULT_ALTITUDE",
    "DEFAULT_STEP_DURATION",
    "MAX_CELL",
    "MAX_ALTITUDE",
    "MAX_STEP_DURATION",
    "MAX_PLAUSIBLE_SPEED",
    "ACCURATE_RADIUS",
    "geo_reference",
    "geo_lint",
    "required_speed",
]

DEFAULT_ALTITUDE = 50.0
"""Metres above the base when the mission has no ``altitude`` (docs/export.md)."""
DEFAULT_STEP_DURATION = 10.0
"""Seconds per step when the mission has no ``step duration`` (docs/export.md)."""

MAX_CELL = 100_000.0
"""Largest cell, in metres (E803): a grid unit of more than 100 km is not a flight plan."""
MAX_ALTITUDE = 10_000.0
"""Highest flight altitude above the base, in metres (E803)."""
MAX_STEP_DURATION = 86_400.0
"""Longest step, in seconds (E803): one day."""

MAX_PLAUSIBLE_SPEED = 20.0
"""Metres per second: a brisk cruise for a survey multirotor. A mission whose
longest neighbour move needs more than this within one step is warned (W801)."""

ACCURATE_RADIUS = 20_000.0
"""Metres from the origin within which grid <-> WGS84 is accurate to 0.1 m (W803)."""


@dataclass(frozen=True)
class _Measure:
    """How one of the three measured statements is checked."""

    keyword: str
    unit: str
    unit_name: str
    maximum: float
    example: str


_CELL = _Measure("cell", "m", "metres", MAX_CELL, "cell 25 m")
_ALTITUDE = _Measure("altitude", "m", "metres", MAX_ALTITUDE, "altitude 60 m")
_STEP = _Measure("step duration", "s", "seconds", MAX_STEP_DURATION, "step duration 10 s")

_CONVERSIONS = {
    "m": {"km": 1000.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048},
    "s": {"ms": 0.001, "min": 60.0, "h": 3600.0},
}
"""Units a user may reach for instead of the required one: the help line converts."""


def _number(value: float) -> str:
    """A measure as a user would write it: ``25``, ``12.5``."""
    return f"{value:.6f}".rstrip("0").rstrip(".") if value != int(value) else str(int(value))


class _GeoChecker:
    def __init__(self) -> None:
        self.diags: list[Diagnostic] = []

    def error(self, code: str, message: str, span: Span, help: str | None = None, notes=()):
        self.diags.append(Diagnostic(code, message, span, help=help, notes=tuple(notes)))

    def once(self, found: list[Statement], what: str) -> Statement | None:
        """The first statement of a kind; repetitions are E206, as for `horizon`."""
        return first_of_each(self, found, lambda s: (what, f"`{what}`")).get(what)

    def degrees(self, value: Real, what: str, bound: int, code: str, help: str) -> float | None:
        if not math.isfinite(value.value) or abs(value.value) > bound:
            self.error(
                code,
                f"the {what} {value.text} is outside -{bound}..{bound} degrees",
                value.span,
                help=help,
            )
            return None
        return value.value

    def measure(self, value: Real, unit: Name | None, m: _Measure) -> float | None:
        ok = self.unit(value, unit, m)
        if value.value <= 0:
            self.error(
                "E803",
                f"`{m.keyword}` must be greater than 0 {m.unit}, not {value.text}",
                value.span,
                help=f"for example `{m.example}`",
            )
            return None
        if value.value > m.maximum:
            self.error(
                "E803",
                f"`{m.keyword}` {value.text} {m.unit} is beyond the limit of "
                f"{_number(m.maximum)} {m.unit}",
                value.span,
            )
            return None
        return value.value if ok else None

    def unit(self, value: Real, unit: Name | None, m: _Measure) -> bool:
        fixed = f"`{m.keyword} {value.text} {m.unit}`"
        if unit is None:
            self.error(
                "E804",
                f"`{m.keyword}` needs its unit: {m.unit_name}",
                value.span,
                help=f"write {fixed}",
            )
            return False
        if unit.value == m.unit:
            return True
        factor = _CONVERSIONS[m.unit].get(unit.value)
        if factor is not None:
            fixed = f"`{m.keyword} {_number(value.value * factor)} {m.unit}`"
        self.error(
            "E804",
            f"the unit of `{m.keyword}` is `{m.unit}` ({m.unit_name}), not `{unit.value}`",
            unit.span,
            help=f"write {fixed}",
        )
        return False


def geo_reference(statements: Sequence[Statement]) -> tuple[GeoReference | None, list[Diagnostic]]:
    """The mission's geo-reference from its statements, and the problems found in them.

    Returns ``(None, ...)`` without ``origin`` or when any geo statement is wrong.
    The diagnostics are errors, and the warning W802 for a ``cell``, ``altitude``
    or ``step duration`` without ``origin`` (shown by lint only, like W1xx).
    """
    c = _GeoChecker()
    by_kind: dict[type, list[Statement]] = {kind: [] for kind in GEO_STATEMENTS}
    for s in statements:  # one pass: a mission may have 10^5 statements, these are few
        found = by_kind.get(type(s))
        if found is not None:
            found.append(s)
    origin = c.once(by_kind[OriginDecl], "origin")
    cell = c.once(by_kind[CellDecl], "cell")
    altitude = c.once(by_kind[AltitudeDecl], "altitude")
    step = c.once(by_kind[StepDurationDecl], "step duration")
    lat = lon = size = height = seconds = None
    if isinstance(origin, OriginDecl):
        a, b = origin.latitude, origin.longitude
        swapped = abs(a.value) <= 180 and abs(b.value) <= 90
        lat = c.degrees(
            a,
            "latitude",
            90,
            "E801",
            f"the latitude comes first: `origin {b.text}, {a.text}`"
            if swapped
            else "a latitude is between -90 (south pole) and 90 (north pole) degrees",
        )
        lon = c.degrees(
            b, "longitude", 180, "E802", "a longitude is between -180 (west) and 180 (east) degrees"
        )
    if isinstance(cell, CellDecl):
        size = c.measure(cell.size, cell.unit, _CELL)
    if isinstance(altitude, AltitudeDecl):
        height = c.measure(altitude.height, altitude.unit, _ALTITUDE)
    if isinstance(step, StepDurationDecl):
        seconds = c.measure(step.seconds, step.unit, _STEP)
    if origin is not None and cell is None:
        c.error(
            "E805",
            "`origin` needs `cell`: how many metres is one grid unit?",
            origin.span,
            help="add a line such as `cell 25 m`",
        )
    if origin is None:
        for s in (cell, altitude, step):
            if s is not None:
                c.diags.append(
                    Diagnostic(
                        "W802",
                        "without `origin` this statement has no effect",
                        s.span,
                        Severity.WARNING,
                        help="add `origin LATITUDE, LONGITUDE` to place the grid on Earth, "
                        "or remove it",
                    )
                )
    if any(d.is_error for d in c.diags) or None in (origin, lat, lon, size):
        return None, c.diags
    return (
        GeoReference(
            latitude=lat,
            longitude=lon,
            cell=size,
            altitude=height if height is not None else DEFAULT_ALTITUDE,
            step_duration=seconds if seconds is not None else DEFAULT_STEP_DURATION,
            span=origin.span,
        ),
        c.diags,
    )


def required_speed(mission: Mission, cell: float, step_duration: float) -> float:
    """Metres per second a UAV needs to make the mission's longest neighbour move in one step."""
    longest = 0
    for p, ns in mission.neighbours.items():
        for q in ns:
            d2 = (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2
            longest = max(longest, d2)
    return math.sqrt(longest) * cell / step_duration


def _warn(code: str, message: str, span: Span, help: str | None = None) -> Diagnostic:
    return Diagnostic(code, message, span, Severity.WARNING, help)


def geo_lint(mission: Mission) -> list[Diagnostic]:
    """W801 and W803 for a checked mission (W802 comes from :func:`geo_reference`)."""
    found: list[Diagnostic] = []
    geo = mission.geo
    if geo is None:
        return found
    span = geo.span or Span.point(mission.source)
    speed = required_speed(mission, geo.cell, geo.step_duration)
    if speed > MAX_PLAUSIBLE_SPEED:
        needed = math.ceil(speed * geo.step_duration / MAX_PLAUSIBLE_SPEED * 10) / 10
        found.append(
            _warn(
                "W801",
                f"a UAV must fly {speed:.1f} m/s to make the longest move "
                f"({speed * geo.step_duration:.0f} m) in one step of "
                f"{_number(geo.step_duration)} s; "
                f"multirotors cruise at up to about {MAX_PLAUSIBLE_SPEED:.0f} m/s",
                span,
                help=f"lengthen the step (`step duration {_number(needed)} s`) "
                "or use a smaller cell",
            )
        )
    far = max(
        (math.hypot(*geo.metres(p)) for p in mission.locations),
        default=0.0,
    )
    if far > ACCURATE_RADIUS:
        found.append(
            _warn(
                "W803",
                f"the mission reaches {far / 1000:.1f} km from the origin; coordinates are "
                f"accurate to 0.1 m only within {ACCURATE_RADIUS / 1000:.0f} km",
                span,
                help="put the origin near the middle of the mission, or use a smaller cell",
            )
        )
    return found
