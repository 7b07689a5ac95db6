"""The checked mission: plain, resolved data that every later stage consumes.

:func:`uavdsl.checks.check_mission` builds a :class:`Mission` from the AST
only when there are no errors, so code downstream may assume everything here
is consistent: names are unique and resolved, every place is a location,
numbers are within :mod:`uavdsl.limits`.

Locations are identified by their coordinates (docs/language.md): two objects
declared at the same coordinates stand at the same location.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

from uavdsl.diagnostics import Span

__all__ = [
    "Point",
    "Event",
    "Flow",
    "GeoReference",
    "NetworkSettings",
    "Mission",
    "neighbour_map",
    "pairs_within",
    "squared_distance",
]

Point = tuple[int, int]

EventKind = Literal["fail", "repair", "abort", "lose", "divert", "block", "unblock"]


def squared_distance(a: Point, b: Point) -> int:
    """Squared Euclidean distance; ranges are compared squared, as in the paper."""
    dx, dy = a[0] - b[0], a[1] - b[1]
    return dx * dx + dy * dy


@dataclass(frozen=True)
class Event:
    """A resolved ground-truth event: its effect holds from ``step`` on (docs/agents.md).

    ``subjects`` are object names (radio nodes for fail/repair, UAVs for
    abort/lose/divert). ``place`` is the destination of ``divert``; ``pair``
    the two locations of ``block`` / ``unblock``, ordered (smaller first).
    """

    step: int
    kind: EventKind
    subjects: tuple[str, ...] = ()
    place: Point | None = None
    pair: tuple[Point, Point] | None = None
    span: Span | None = field(default=None, compare=False)


# -- the unreliable network (docs/network.md) -----------------------------------------

Discipline = Literal["mission", "fifo"]


@dataclass(frozen=True)
class Flow:
    """A background flow: ``rate`` messages per step from ``source`` to ``destination``.

    Active at the steps ``start..end`` inclusive (``end`` ``None``: to the horizon).
    """

    source: str
    destination: str
    rate: int
    start: int = 0
    end: int | None = None
    span: Span | None = field(default=None, compare=False)

    def active(self, step: int) -> bool:
        return self.start <= step and (self.end is None or step <= self.end)


@dataclass(frozen=True)
class NetworkSettings:
    """The simulated network's parameters; the defaults are the ideal network.

    ``bandwidth`` is in messages per link, per direction, per step (``None``:
    unlimited); ``loss_near`` and ``loss_far`` are the loss percentages of one
    message over a link of length 0 and of length the radio range (linear in
    between); ``picture_size`` is in messages. ``declared`` is true when the
    mission file has any ``network``, ``picture`` or ``traffic`` statement,
    which makes simulation use the unreliable network.
    """

    bandwidth: int | None = None
    loss_near: float = 0.0
    loss_far: float = 0.0
    picture_size: int = 1
    priority: Discipline = "mission"
    flows: tuple[Flow, ...] = ()
    declared: bool = False
    spans: Mapping[str, Span] = field(default_factory=dict, compare=False)
    """Where each setting was given (``bandwidth``, ``loss``, ``picture``, ``priority``)."""

    @property
    def ideal(self) -> bool:
        """Whether the unreliable network would behave exactly as the ideal one."""
        return (
            self.bandwidth is None and self.loss_near == 0 and self.loss_far == 0 and not self.flows
        )


def pairs_within(points: Sequence[Point], radius: int) -> Iterator[tuple[int, int]]:
    """Index pairs ``(i, j)``, ``i < j``, of points within ``radius`` (squared compare).

    Points are bucketed into cells one radius wide, so only neighbouring cells
    are compared: linear in the number of points for evenly spread locations.
    """
    r2 = radius * radius
    cell = max(radius, 1)
    grid: dict[Point, list[int]] = defaultdict(list)
    for i, p in enumerate(points):
        grid[(p[0] // cell, p[1] // cell)].append(i)
    for i, p in enumerate(points):
        cx, cy = p[0] // cell, p[1] // cell
        for gx in (cx - 1, cx, cx + 1):
            for gy in (cy - 1, cy, cy + 1):
                for j in grid.get((gx, gy), ()):
                    if j > i and squared_distance(p, points[j]) <= r2:
                        yield (i, j)


def neighbour_map(
    locations: tuple[Point, ...],
    move_range: int,
    links: frozenset[tuple[Point, Point]] = frozenset(),
    nofly: frozenset[tuple[Point, Point]] = frozenset(),
) -> dict[Point, tuple[Point, ...]]:
    """Neighbours of every location (docs/world-model.md).

    Distinct locations within the move range, plus ``link`` pairs, minus
    ``nofly`` pairs.
    """
    result: dict[Point, set[Point]] = {p: set() for p in locations}
    for i, j in pairs_within(locations, move_range):
        a, b = locations[i], locations[j]
        result[a].add(b)
        result[b].add(a)
    for a, b in links:
        result[a].add(b)
        result[b].add(a)
    for a, b in nofly:
        result[a].discard(b)
        result[b].discard(a)
    return {p: tuple(sorted(ns)) for p, ns in result.items()}


@dataclass(frozen=True)
class GeoReference:
    """Where the grid is on Earth and how fast it is flown (docs/export.md).

    Grid point (0, 0) is at WGS84 ``latitude``, ``longitude`` (degrees); x grows
    east and y grows north, ``cell`` metres per grid unit. UAVs fly at
    ``altitude`` metres above the base, and one step lasts ``step_duration``
    seconds. ``span`` is the ``origin`` statement.
    """

    latitude: float
    longitude: float
    cell: float
    altitude: float = 50.0
    step_duration: float = 10.0
    span: Span | None = field(default=None, compare=False)

    def metres(self, p: Point) -> tuple[float, float]:
        """East and north of the origin, in metres, of a grid point."""
        return (p[0] * self.cell, p[1] * self.cell)


@dataclass(frozen=True)
class Mission:
    """A mission after resolution and checks; see the module docstring.

    Name tuples keep declaration order (which is also output order).
    ``position`` maps every named object, UAVs included (their start), to its
    location. ``locations`` is sorted and unique. Pairs in ``links`` and
    ``nofly`` are ordered (smaller point first). ``events`` are sorted by step,
    ties kept in source order.
    """

    name: str
    source: str
    radio_range: int
    move_range: int
    sensing_range: int
    horizon: int
    base: str
    relays: tuple[str, ...]
    targets: tuple[str, ...]
    uavs: tuple[str, ...]
    position: Mapping[str, Point]
    locations: tuple[Point, ...]
    waypoints: tuple[str, ...] = ()
    links: frozenset[tuple[Point, Point]] = frozenset()
    nofly: frozenset[tuple[Point, Point]] = frozenset()
    events: tuple[Event, ...] = ()
    objectives: tuple[str, ...] = ("length", "staleness")
    description: str | None = None
    spans: Mapping[str, Span] = field(default_factory=dict, compare=False)
    """Where each name was declared, for diagnostics of later stages."""
    geo: GeoReference | None = None
    """The grid's place on Earth (``origin`` and friends); None without ``origin``."""
    network: NetworkSettings = NetworkSettings()
    """The simulated network's settings (docs/network.md); the default is the ideal network."""
    lost_link: str = "return"
    """``return`` (to the base, the default) or ``hold``: what a UAV does when its radio
    is down or it finds no plan (``lost link hold|return``, docs/agents.md)."""
    share_plans: bool = False
    """``share plans``: in simulation each agent tells its partners in contact the plans it
    adopts, and they expect those instead of the mission plan; the planner ignores it."""
    files: tuple[str, ...] = field(default=(), compare=False)
    """Every file the mission was read from (the root, then its includes), as named in
    spans; commands refuse to write their outputs over any of them."""

    @property
    def radio_nodes(self) -> tuple[str, ...]:
        """The base, the relays and the UAVs (docs/world-model.md)."""
        return (self.base, *self.relays, *self.uavs)

    @cached_property
    def neighbours(self) -> dict[Point, tuple[Point, ...]]:
        return neighbour_map(self.locations, self.move_range, self.links, self.nofly)

    @cached_property
    def names_at(self) -> dict[Point, tuple[str, ...]]:
        """The named fixed objects standing at each location (UAVs excluded)."""
        at: dict[Point, list[str]] = defaultdict(list)
        for n in (self.base, *self.relays, *self.targets, *self.waypoints):
            at[self.position[n]].append(n)
        return {p: tuple(ns) for p, ns in at.items()}

    def place_label(self, p: Point) -> str:
        """A human label for a location: its first object name, else ``(x, y)``."""
        names = self.names_at.get(p)
        return names[0] if names else f"({p[0]}, {p[1]})"
