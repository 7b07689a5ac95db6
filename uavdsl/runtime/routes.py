"""Shortest paths over the usable neighbour graph, for diverted UAVs and the agents' fallback.

Pure functions of the static map (``Mission.neighbours``) and a set of blocked
pairs; ties are broken by the sorted order of neighbours, so routes are
deterministic.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Collection, Mapping

from uavdsl.model import Point

__all__ = ["ordered_pair", "shortest_path", "next_hop"]


def ordered_pair(a: Point, b: Point) -> tuple[Point, Point]:
    """A neighbour pair with the smaller point first, as ``Mission.nofly`` and events store it."""
    return (a, b) if a <= b else (b, a)


def shortest_path(
    neighbours: Mapping[Point, tuple[Point, ...]],
    start: Point,
    goal: Callable[[Point], bool],
    blocked: Collection[tuple[Point, Point]] = (),
) -> tuple[Point, ...] | None:
    """The shortest path from ``start`` to the first location satisfying ``goal``.

    Breadth-first over neighbour pairs that are not ``blocked``; ``None`` when no
    such location is reachable. The path includes ``start``.
    """
    if goal(start):
        return (start,)
    parent: dict[Point, Point] = {start: start}
    queue = deque([start])
    while queue:
        here = queue.popleft()
        for there in neighbours.get(here, ()):
            if there in parent or ordered_pair(here, there) in blocked:
                continue
            parent[there] = here
            if goal(there):
                path = [there]
                while path[-1] != start:
                    path.append(parent[path[-1]])
                return tuple(reversed(path))
            queue.append(there)
    return None


def next_hop(
    neighbours: Mapping[Point, tuple[Point, ...]],
    here: Point,
    goal: Callable[[Point], bool],
    blocked: Collection[tuple[Point, Point]] = (),
) -> Point:
    """Where to go next on a shortest path towards ``goal``; ``here`` when there or unreachable."""
    path = shortest_path(neighbours, here, goal, blocked)
    return path[1] if path is not None and len(path) > 1 else here
