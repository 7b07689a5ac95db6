"""Lint: warnings (W1xx) about a checked mission that is legal but probably not what was meant.

Every check here is a graph or geometry question answered in time linear in the
mission's size (one breadth-first search over the neighbour graph, grid
buckets for radio-range questions), so lint stays cheap on 10^5 locations.

The graph helpers are public because the planner reuses them to explain why no
plan exists (:func:`earliest_arrival`, :func:`delivery_lower_bound`).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass

from uavdsl.checks.events import event_issues
from uavdsl.checks.geo import geo_lint
from uavdsl.checks.network import network_lint
from uavdsl.diagnostics import Diagnostic, Severity, Span
from uavdsl.model import Mission, Point, squared_distance

__all__ = [
    "lint",
    "earliest_arrival",
    "base_contact_locations",
    "delivery_lower_bound",
    "DeliveryBounds",
    "delivery_bounds",
]


def earliest_arrival(mission: Mission, sources: Iterable[Point]) -> dict[Point, int]:
    """Fewest steps from the nearest of ``sources`` to every location reachable from them.

    A multi-source breadth-first search over ``mission.neighbours`` (move range,
    ``link`` and ``nofly``; events are ignored, as the planner ignores them).
    """
    neighbours = mission.neighbours
    dist: dict[Point, int] = {}
    queue: deque[Point] = deque()
    for s in sources:
        if s not in dist:
            dist[s] = 0
            queue.append(s)
    pop, push = queue.popleft, queue.append
    while queue:
        p = pop()
        d = dist[p] + 1
        for q in neighbours[p]:
            if q not in dist:
                dist[q] = d
                push(q)
    return dist


class _Nearby:
    """'Which of these points lie within ``radius`` of p?' in time independent of their number.

    With a small radius the integer offsets within it are tried against a set of
    the points; with a large one (more offsets than points) the points are
    bucketed in square cells one radius wide and the 3 x 3 cells around p are
    scanned. Either way the cost per query does not grow with the mission.
    """

    def __init__(self, points: Iterable[Point], radius: int) -> None:
        self.points = set(points)
        self.r2 = radius * radius
        self.cell = max(radius, 1)
        self.offsets: list[Point] | None = None
        self.grid: dict[Point, list[Point]] = {}
        if (2 * radius + 1) ** 2 <= max(len(self.points), 1):
            span = range(-radius, radius + 1)
            within = [(dx, dy) for dx in span for dy in span if dx * dx + dy * dy <= self.r2]
            self.offsets = sorted(within, key=lambda d: (d[0] * d[0] + d[1] * d[1], d))
        else:
            for p in self.points:
                self.grid.setdefault((p[0] // self.cell, p[1] // self.cell), []).append(p)

    def near(self, p: Point) -> Iterator[Point]:
        """The points within the radius of ``p`` (nearest first when offsets are used)."""
        x, y = p
        if self.offsets is not None:
            points = self.points
            for dx, dy in self.offsets:
                q = (x + dx, y + dy)
                if q in points:
                    yield q
            return
        cx, cy = x // self.cell, y // self.cell
        for gx in (cx - 1, cx, cx + 1):
            for gy in (cy - 1, cy, cy + 1):
                for q in self.grid.get((gx, gy), ()):
                    if squared_distance(p, q) <= self.r2:
                        yield q

    def any_near(self, p: Point) -> bool:
        return next(self.near(p), None) is not None


def _fixed_components(mission: Mission) -> dict[str, int]:
    """Connected components of the fixed radio network (base and relays, all up)."""
    nodes = (mission.base, *mission.relays)
    at: dict[Point, list[str]] = {}
    for n in nodes:
        at.setdefault(mission.position[n], []).append(n)
    nearby = _Nearby(at, mission.radio_range)
    component: dict[str, int] = {}
    for cid, start in enumerate(nodes):
        if start in component:
            continue
        component[start] = cid
        stack = [start]
        while stack:
            n = stack.pop()
            for q in nearby.near(mission.position[n]):
                for m in at[q]:
                    if m not in component:
                        component[m] = cid
                        stack.append(m)
    return component


def base_contact_locations(mission: Mission) -> frozenset[Point]:
    """Locations from which a UAV is in radio contact with the base in the ideal network.

    Those within radio range of the base or of a relay linked to it through a
    chain of relays (fixed nodes are always up in the planner's world). Any
    picture the base receives arrives while some UAV stands at one of these.
    """
    component = _fixed_components(mission)
    home = component[mission.base]
    nodes = {mission.position[n] for n, c in component.items() if c == home}
    nearby = _Nearby(mission.locations, mission.radio_range)
    return frozenset(q for p in nodes for q in nearby.near(p))


@dataclass(frozen=True)
class DeliveryBounds:
    """Optimistic lower bounds, per target, under the ideal network (docs/world-model.md).

    ``taken[t]`` is the fewest steps for any UAV to stand at ``t``;
    ``received[t]`` a lower bound on the step at which the base can have its
    picture. A target missing from ``taken`` is unreachable; one missing from
    ``received`` (but reachable) can never be delivered.
    """

    taken: Mapping[str, int]
    received: Mapping[str, int]


def delivery_bounds(
    mission: Mission, from_starts: Mapping[Point, int] | None = None
) -> DeliveryBounds:
    """Sound lower bounds on ``taken(t)`` and ``received(t)``; see :class:`DeliveryBounds`.

    At the step the base first has a picture, some UAV stands within radio range
    of the base's fixed component (the last hop into it is a UAV), so
    ``received(t) >= max(taken(t), e)`` with ``e`` the earliest step a UAV can
    stand at such a location. With a single UAV, that UAV must also fly from
    the target into that range, which adds the distance from the target to it.
    ``from_starts`` is :func:`earliest_arrival` from the UAV starts, if known.
    """
    if from_starts is None:
        from_starts = earliest_arrival(mission, [mission.position[u] for u in mission.uavs])
    contact = base_contact_locations(mission)
    reach_contact = [from_starts[p] for p in contact if p in from_starts]
    earliest_contact = min(reach_contact) if reach_contact else None
    to_contact = earliest_arrival(mission, contact) if len(mission.uavs) == 1 else {}
    taken: dict[str, int] = {}
    received: dict[str, int] = {}
    for t in mission.targets:
        loc = mission.position[t]
        if loc not in from_starts:
            continue
        taken[t] = from_starts[loc]
        if earliest_contact is None:
            continue
        if len(mission.uavs) == 1:
            if loc in to_contact:
                received[t] = taken[t] + to_contact[loc]
        else:
            received[t] = max(taken[t], earliest_contact)
    return DeliveryBounds(taken, received)


def delivery_lower_bound(mission: Mission, target: str) -> int | None:
    """A lower bound on ``received(target)``; None when its picture can never reach the base."""
    return delivery_bounds(mission).received.get(target)


def _warn(code: str, message: str, span: Span, help: str | None = None, notes=()) -> Diagnostic:
    return Diagnostic(code, message, span, Severity.WARNING, help, tuple(notes))


def _span(mission: Mission, name: str) -> Span:
    return mission.spans.get(name) or Span.point(mission.source)


def lint(mission: Mission) -> list[Diagnostic]:
    """All lint warnings for a checked mission, sorted (file, line, column, code)."""
    starts = [mission.position[u] for u in mission.uavs]
    reachable = earliest_arrival(mission, starts)
    found: list[Diagnostic] = []
    found += _unreachable_targets(mission, reachable)
    found += _isolated_relays(mission, reachable)
    found += _colocated(mission)
    found += _undeliverable(mission, reachable)
    found += _unused_waypoints(mission, reachable)
    found += _idle_events(mission)
    found += geo_lint(mission)
    found += network_lint(mission)
    return sorted(found, key=Diagnostic.sort_key)


def _unreachable_targets(mission: Mission, reachable: Mapping[Point, int]) -> list[Diagnostic]:
    return [
        _warn(
            "W101",
            f"no UAV can reach target `{t}`: no chain of neighbour pairs leads to it",
            _span(mission, t),
            help="add waypoints or a `link` towards it, or increase the move range",
        )
        for t in mission.targets
        if mission.position[t] not in reachable
    ]


def _isolated_relays(mission: Mission, reachable: Mapping[Point, int]) -> list[Diagnostic]:
    component = _fixed_components(mission)
    nearby = _Nearby(reachable, mission.radio_range)
    useful: set[int] = set()
    for n, c in component.items():
        if c not in useful and nearby.any_near(mission.position[n]):
            useful.add(c)
    return [
        _warn(
            "W102",
            f"relay `{r}` can never be in radio contact with a UAV: no location a UAV can "
            "reach is within radio range of it or of the relays linked to it",
            _span(mission, r),
            help="move it closer to the UAVs' locations, or remove it",
        )
        for r in mission.relays
        if component[r] not in useful
    ]


def _colocated(mission: Mission) -> list[Diagnostic]:
    """Base, relays and targets sharing a location; waypoints and UAVs may share freely."""
    kind = {mission.base: "base"}
    kind.update((r, "relay") for r in mission.relays)
    kind.update((t, "target") for t in mission.targets)
    by_place: dict[Point, list[str]] = {}
    for n in kind:
        by_place.setdefault(mission.position[n], []).append(n)
    found = []
    for names in by_place.values():
        if len(names) < 2:
            continue
        first, *others = sorted(names, key=lambda n: _span(mission, n))
        for n in others:
            found.append(
                _warn(
                    "W103",
                    f"{kind[n]} `{n}` stands at the same location as {kind[first]} `{first}`",
                    _span(mission, n),
                    help="give it its own coordinates, or name the location with a waypoint",
                    notes=[(f"`{first}` is declared here", _span(mission, first))],
                )
            )
    return found


def _undeliverable(mission: Mission, reachable: Mapping[Point, int]) -> list[Diagnostic]:
    bounds = delivery_bounds(mission, reachable)
    found = []
    for t in mission.targets:
        if t not in bounds.taken:
            continue  # unreachable: W101 says so already
        bound = bounds.received.get(t)
        if bound is None:
            why = "no UAV can get within radio range of the base's network"
        elif bound > mission.horizon:
            why = f"even optimistically it arrives at step {bound} at the earliest"
        else:
            continue
        found.append(
            _warn(
                "W104",
                f"the picture of target `{t}` cannot reach the base within the horizon "
                f"{mission.horizon}: {why}",
                _span(mission, t),
                help="raise the horizon, add relays or UAVs, or move the target closer",
            )
        )
    return found


def _unused_waypoints(mission: Mission, reachable: Mapping[Point, int]) -> list[Diagnostic]:
    return [
        _warn(
            "W105",
            f"no UAV can ever reach waypoint `{w}`",
            _span(mission, w),
            help="connect it to other locations (move range or `link`), or remove it",
        )
        for w in mission.waypoints
        if mission.position[w] not in reachable
    ]


def _idle_events(mission: Mission) -> list[Diagnostic]:
    return [
        _warn(
            "W106", f"event without effect: {i.message}", i.event.span or Span.point(mission.source)
        )
        for i in event_issues(mission.events, mission.neighbours)
        if i.code == "W106"
    ]
