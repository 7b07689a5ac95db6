"""The abstract syntax tree of a mission file: frozen dataclasses, each with a span.

The AST is what the user wrote, nothing resolved: names are still names,
places are still either names or coordinates, and ``include`` statements are
kept (the loader records which file each statement came from in its span).
Resolution and checks happen in :mod:`uavdsl.checks`, which turns a list of
statements into a :class:`uavdsl.model.Mission`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from uavdsl.diagnostics import Span

__all__ = [
    "Name",
    "Number",
    "Coord",
    "Place",
    "MissionDecl",
    "RangeDecl",
    "HorizonDecl",
    "ObjectDecl",
    "LatticeDecl",
    "UavDecl",
    "LinkDecl",
    "NoflyDecl",
    "IncludeDecl",
    "OptimizeDecl",
    "EventDecl",
    "Real",
    "OriginDecl",
    "CellDecl",
    "AltitudeDecl",
    "StepDurationDecl",
    "GEO_STATEMENTS",
    "Percent",
    "BandwidthDecl",
    "LossDecl",
    "PriorityDecl",
    "PictureSizeDecl",
    "TrafficDecl",
    "NETWORK_STATEMENTS",
    "LostLinkDecl",
    "SharePlansDecl",
    "Statement",
    "MissionFile",
    "OBJECT_KINDS",
    "EVENT_KINDS",
    "RANGE_KINDS",
    "OBJECTIVES",
    "LOST_LINK_BEHAVIOURS",
]


@dataclass(frozen=True)
class Name:
    """A reference to (or the declaration of) a named object."""

    value: str
    span: Span


@dataclass(frozen=True)
class Number:
    """An integer literal with its position, so limit checks can point at it."""

    value: int
    span: Span


@dataclass(frozen=True)
class Coord:
    """A coordinate place ``(X, Y)`` in grid units."""

    x: Number
    y: Number
    span: Span

    @property
    def point(self) -> tuple[int, int]:
        return (self.x.value, self.y.value)


Place = Name | Coord
"""A place is the name of a declared object or a coordinate (docs/language.md)."""

OBJECT_KINDS = ("base", "relay", "target", "waypoint")
RANGE_KINDS = ("radio", "move", "sensing")
EVENT_KINDS = ("fail", "repair", "abort", "lose", "divert", "block", "unblock")
OBJECTIVES = ("length", "staleness")
LOST_LINK_BEHAVIOURS = ("return", "hold")
"""What a UAV does when its radio is down or it finds no plan; the first is the default."""


@dataclass(frozen=True)
class MissionDecl:
    """``mission NAME`` with the optional description string on the next line."""

    name: Name
    description: str | None
    span: Span


@dataclass(frozen=True)
class RangeDecl:
    """``radio range N``, ``move range N`` or ``sensing range N``."""

    kind: Literal["radio", "move", "sensing"]
    value: Number
    span: Span


@dataclass(frozen=True)
class HorizonDecl:
    value: Number
    span: Span


@dataclass(frozen=True)
class ObjectDecl:
    """``base|relay|target|waypoint NAME at PLACE``."""

    kind: Literal["base", "relay", "target", "waypoint"]
    name: Name
    at: Place
    span: Span


@dataclass(frozen=True)
class LatticeDecl:
    """``waypoints from (X0, Y0) to (X1, Y1) step S``: inclusive bounds."""

    start: Coord
    end: Coord
    step: Number
    span: Span


@dataclass(frozen=True)
class UavDecl:
    name: Name
    at: Place
    span: Span


@dataclass(frozen=True)
class LinkDecl:
    """``link A -- B``: an extra neighbour pair, both directions."""

    a: Place
    b: Place
    span: Span


@dataclass(frozen=True)
class NoflyDecl:
    """``nofly A -- B``: removes a neighbour pair, both directions."""

    a: Place
    b: Place
    span: Span


@dataclass(frozen=True)
class IncludeDecl:
    """``include "PATH"``: the path as written, relative to the including file."""

    path: str
    span: Span


@dataclass(frozen=True)
class OptimizeDecl:
    """``optimize length, staleness`` (objectives in priority order)."""

    objectives: tuple[Name, ...]
    span: Span


@dataclass(frozen=True)
class EventDecl:
    """``at step N: KIND ...`` -- a ground-truth event for simulation.

    ``subjects`` are the named nodes or UAVs (``fail``, ``repair``, ``abort``,
    ``lose``, and the UAV of ``divert``). ``places`` holds the destination of
    ``divert`` or the two ends of ``block`` / ``unblock``.
    """

    step: Number
    kind: Literal["fail", "repair", "abort", "lose", "divert", "block", "unblock"]
    subjects: tuple[Name, ...]
    places: tuple[Place, ...]
    span: Span


# -- geo-reference (docs/export.md) -------------------------------------------------


@dataclass(frozen=True)
class Real:
    """A number literal that may have a fractional part (``47.397742``, ``25``, ``-0.5``).

    ``text`` is the literal as written, so messages can quote it exactly.
    """

    value: float
    text: str
    span: Span


@dataclass(frozen=True)
class OriginDecl:
    """``origin LAT, LON``: the WGS84 latitude and longitude of grid point (0, 0)."""

    latitude: Real
    longitude: Real
    span: Span


@dataclass(frozen=True)
class CellDecl:
    """``cell N m``: metres per grid unit. ``unit`` is the word after the number, if any."""

    size: Real
    unit: Name | None
    span: Span


@dataclass(frozen=True)
class AltitudeDecl:
    """``altitude N m``: the flight altitude above the base."""

    height: Real
    unit: Name | None
    span: Span


@dataclass(frozen=True)
class StepDurationDecl:
    """``step duration N s``: seconds per step."""

    seconds: Real
    unit: Name | None
    span: Span


GEO_STATEMENTS = (OriginDecl, CellDecl, AltitudeDecl, StepDurationDecl)
"""The statements that place the grid on Earth; a mission without them means what it did."""


# -- the unreliable network (docs/network.md) -----------------------------------------


@dataclass(frozen=True)
class Percent:
    """A percentage ``A%`` or ``A.B%``: a :class:`Real` and the ``%`` sign after it.

    ``spaced`` is true when white space separates the number from its sign
    (``5 %``), which the checks refuse.
    """

    number: Real
    spaced: bool
    span: Span

    @property
    def value(self) -> float:
        return self.number.value


@dataclass(frozen=True)
class BandwidthDecl:
    """``network bandwidth N``: messages per link, per direction, per step."""

    value: Number
    span: Span


@dataclass(frozen=True)
class LossDecl:
    """``network loss A% to B%``: loss linear in a link's length, A% at 0, B% at the radio range."""

    near: Percent
    far: Percent
    span: Span


@dataclass(frozen=True)
class PriorityDecl:
    """``network priority mission|fifo``: the queue discipline of every node."""

    discipline: Name
    span: Span


@dataclass(frozen=True)
class PictureSizeDecl:
    """``picture size N``: messages per picture."""

    value: Number
    span: Span


@dataclass(frozen=True)
class TrafficDecl:
    """``traffic A -> B rate R [from step N to step M]``: a background flow."""

    source: Name
    destination: Name
    rate: Number
    start: Number | None
    end: Number | None
    span: Span


NETWORK_STATEMENTS = (BandwidthDecl, LossDecl, PriorityDecl, PictureSizeDecl, TrafficDecl)
"""The statements that make ``simulate`` use the unreliable network (docs/network.md)."""


@dataclass(frozen=True)
class LostLinkDecl:
    """``lost link hold|return``: the UAVs' lost-link behaviour (default ``return``)."""

    behaviour: Literal["hold", "return"]
    span: Span


@dataclass(frozen=True)
class SharePlansDecl:
    """``share plans``: in simulation each agent tells its partners in contact the plans it
    adopts, so they expect those rather than the mission plan (default: not shared)."""

    span: Span


Statement = (
    MissionDecl
    | RangeDecl
    | HorizonDecl
    | ObjectDecl
    | LatticeDecl
    | UavDecl
    | LinkDecl
    | NoflyDecl
    | IncludeDecl
    | OptimizeDecl
    | EventDecl
    | OriginDecl
    | CellDecl
    | AltitudeDecl
    | StepDurationDecl
    | BandwidthDecl
    | LossDecl
    | PriorityDecl
    | PictureSizeDecl
    | TrafficDecl
    | LostLinkDecl
    | SharePlansDecl
)


@dataclass(frozen=True)
class MissionFile:
    """One parsed file: its statements in source order (includes not expanded)."""

    path: str
    statements: tuple[Statement, ...]
