"""Build small checked :class:`~uavdsl.model.Mission` objects directly in Python.

Tests of later stages need missions without going through the parser. This
helper computes what the checks would: ``position`` for every named object
(UAVs at their start), the sorted unique ``locations``, ordered ``link`` /
``nofly`` pairs, and events sorted by step.

    >>> m = tiny_mission(targets={"t1": (3, 0)}, uavs={"u1": "hb"}, locations=[(6, 0)])
    >>> m.locations
    ((0, 0), (3, 0), (6, 0))
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from uavdsl.model import Event, Mission, Point

__all__ = ["tiny_mission", "line_mission", "BRIDGE_LINE"]


def _pair(a: Point, b: Point) -> tuple[Point, Point]:
    return (a, b) if a <= b else (b, a)


def tiny_mission(
    *,
    targets: Mapping[str, Point],
    uavs: Mapping[str, Point | str],
    base: Point = (0, 0),
    base_name: str = "hb",
    relays: Mapping[str, Point] | None = None,
    waypoints: Mapping[str, Point] | None = None,
    locations: Iterable[Point] = (),
    radio_range: int = 3,
    move_range: int = 3,
    sensing_range: int | None = None,
    horizon: int = 8,
    links: Iterable[tuple[Point, Point]] = (),
    nofly: Iterable[tuple[Point, Point]] = (),
    events: Iterable[Event] = (),
    objectives: tuple[str, ...] = ("length", "staleness"),
    name: str = "tiny",
) -> Mission:
    """A consistent mission; ``uavs`` start at a point or at a named object.

    ``locations`` are extra unnamed locations (like generated waypoints). Every
    point used by a link, a nofly pair or a divert must already be a location.
    """
    relays = dict(relays or {})
    waypoints = dict(waypoints or {})
    position: dict[str, Point] = {base_name: base, **relays, **targets, **waypoints}
    names = [base_name, *relays, *targets, *waypoints, *uavs]
    if len(set(names)) != len(names):
        raise ValueError(f"names must be unique: {names}")
    for u, start in uavs.items():
        position[u] = position[start] if isinstance(start, str) else start
    points = set(position[n] for n in position if n not in uavs) | set(locations)
    for u in uavs:
        if position[u] not in points:
            raise ValueError(f"uav {u} starts at {position[u]}, which is not a location")
    link_pairs = frozenset(_pair(a, b) for a, b in links)
    nofly_pairs = frozenset(_pair(a, b) for a, b in nofly)
    for a, b in link_pairs | nofly_pairs:
        if a not in points or b not in points:
            raise ValueError(f"pair {a} -- {b} names a point that is not a location")
    return Mission(
        name=name,
        source=f"<{name}>",
        radio_range=radio_range,
        move_range=move_range,
        sensing_range=move_range if sensing_range is None else sensing_range,
        horizon=horizon,
        base=base_name,
        relays=tuple(relays),
        targets=tuple(targets),
        uavs=tuple(uavs),
        position=position,
        locations=tuple(sorted(points)),
        waypoints=tuple(waypoints),
        links=link_pairs,
        nofly=nofly_pairs,
        events=tuple(sorted(events, key=lambda e: e.step)),
        objectives=objectives,
    )


def line_mission(
    length: int,
    *,
    targets: Mapping[str, int],
    relays: Mapping[str, int] | None = None,
    uavs: Iterable[str] = ("u1",),
    radio_range: int = 1,
    horizon: int = 8,
    objectives: tuple[str, ...] = ("length", "staleness"),
) -> Mission:
    """Locations ``(0, 0) .. (length, 0)`` one move apart; the base at ``x = 0``, UAVs there.

    ``targets`` and ``relays`` give an ``x`` each. The smallest mission shape that
    still has relays, bridges and staleness.
    """
    return tiny_mission(
        targets={t: (x, 0) for t, x in targets.items()},
        relays={r: (x, 0) for r, x in (relays or {}).items()},
        uavs={u: "hb" for u in uavs},
        locations=[(x, 0) for x in range(length + 1)],
        radio_range=radio_range,
        move_range=1,
        horizon=horizon,
        objectives=objectives,
    )


def watched_line(events: Iterable[Event] = ()) -> Mission:
    """u2 flies east along a line of five locations; u1 stays at the base and watches
    (sensing range 1, radio range 1): what u1 sees of u2 is what its diagnoses explain."""
    return tiny_mission(
        targets={"t1": (4, 0)},
        uavs={"u1": "hb", "u2": "hb"},
        locations=[(x, 0) for x in range(5)],
        radio_range=1,
        move_range=1,
        sensing_range=1,
        horizon=8,
        events=events,
    )


BRIDGE_LINE = """\
mission bridge_line
radio range 2
move range 1
horizon 10
base hb at (0, 0)
target t1 at (4, 0)
waypoints from (0, 0) to (4, 0) step 1
uav u1 at hb
uav u2 at hb
"""
"""Mission text: a target four steps out on a line, reached with u2 as a radio bridge."""
