"""A constructive plan in plain Python: greedy target tours, then back into contact.

The planner's search can take long to find any plan on large missions (many
UAVs, targets spread over hundreds of locations). This module builds one
plan quickly and without a solver: targets are handed out one at a time to the
UAV that can add them to its tour at the least cost (the tour's finish time,
including the way back), each UAV flies its tour along shortest paths (BFS over
``mission.neighbours``) and then back to where its pictures reach the base
(strategy ``aware``: the nearest location in contact with the base's fixed
network; ``unaware``: the base's location; ``optimistic``: nowhere, a picture
arrives when taken). The plan is measured by the world model
(:func:`uavdsl.world.evaluate`), so its metrics are exact. It is a first
answer and a guide for the solver (:mod:`uavdsl.solve.planner`), never a claim
of optimality.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from uavdsl.model import Mission, Point

__all__ = ["GreedyPlan", "greedy_plan"]


@dataclass(frozen=True)
class GreedyPlan:
    """Paths per UAV (steps ``0..length``) and the metrics the world model gives them."""

    paths: Mapping[str, tuple[Point, ...]]
    length: int
    staleness: int


def greedy_plan(mission: Mission, strategy: str = "aware") -> GreedyPlan | None:
    """The best of a few greedy constructions, or ``None`` when none reaches the goal.

    Deterministic: ties are broken by declaration order and sorted coordinates.
    """
    from uavdsl.checks.lint import base_contact_locations, earliest_arrival
    from uavdsl.world import evaluate

    if not mission.uavs or not mission.targets:
        return None
    if strategy == "aware":
        home: frozenset[Point] | None = base_contact_locations(mission)
    elif strategy == "unaware":
        home = frozenset({mission.position[mission.base]})
    else:
        home = None
    if home is not None and not home:
        return None
    neighbours = mission.neighbours
    sites = sorted({mission.position[t] for t in mission.targets})
    starts = {u: mission.position[u] for u in mission.uavs}
    trees = {p: earliest_arrival(mission, [p]) for p in sorted({*sites, *starts.values()})}
    to_home = earliest_arrival(mission, sorted(home)) if home is not None else None
    best: GreedyPlan | None = None
    for weight in (1, 2, 0):
        tours = _assign(mission, sites, starts, trees, to_home, weight)
        if tours is None:
            continue
        paths = _fly(neighbours, starts, tours, trees, to_home)
        horizon_paths = {u: p[: mission.horizon + 1] for u, p in paths.items()}
        metrics = evaluate(mission, horizon_paths, strategy).metrics
        if metrics.length is None:
            continue
        length = metrics.length
        candidate = GreedyPlan(
            paths=_order_twins(mission, {u: _pad(p, length) for u, p in horizon_paths.items()}),
            length=length,
            staleness=metrics.staleness or 0,
        )
        if best is None or (candidate.length, candidate.staleness) < (best.length, best.staleness):
            best = candidate
    return best


def _assign(
    mission: Mission,
    sites: list[Point],
    starts: Mapping[str, Point],
    trees: Mapping[Point, dict[Point, int]],
    to_home: dict[Point, int] | None,
    weight: int,
) -> dict[str, list[Point]] | None:
    """Cheapest insertion at tour ends: minimize (makespan, weight * added steps)."""
    tours: dict[str, list[Point]] = {u: [] for u in mission.uavs}
    time = {u: 0 for u in mission.uavs}
    left = list(sites)

    def back(p: Point) -> int:
        return 0 if to_home is None else to_home.get(p, 10**6)

    def finish(u: str) -> int:
        end = tours[u][-1] if tours[u] else starts[u]
        return time[u] + (back(end) if tours[u] else 0)

    while left:
        choice = None
        for site in left:
            for u in mission.uavs:
                end = tours[u][-1] if tours[u] else starts[u]
                d = trees[end].get(site) if end in trees else None
                if d is None:
                    continue
                done = time[u] + d + back(site)
                span = max([done] + [finish(v) for v in mission.uavs if v != u])
                key = (span, weight * d + done, mission.uavs.index(u), site)
                if choice is None or key < choice[0]:
                    choice = (key, u, site, d)
        if choice is None:
            return None
        _, u, site, d = choice
        tours[u].append(site)
        time[u] += d
        left.remove(site)
    return tours


def _fly(
    neighbours: Mapping[Point, Sequence[Point]],
    starts: Mapping[str, Point],
    tours: Mapping[str, list[Point]],
    trees: Mapping[Point, dict[Point, int]],
    to_home: dict[Point, int] | None,
) -> dict[str, tuple[Point, ...]]:
    """Shortest paths through each tour, then down the distance-to-home gradient."""
    paths: dict[str, tuple[Point, ...]] = {}
    for u, tour in tours.items():
        path = [starts[u]]
        for site in tour:
            dist = trees[site]
            while path[-1] != site:
                here = path[-1]
                path.append(min(q for q in neighbours[here] if dist.get(q, -1) == dist[here] - 1))
        if to_home is not None and tour:
            while to_home.get(path[-1], 0) > 0:
                here = path[-1]
                path.append(
                    min(q for q in neighbours[here] if to_home.get(q, -1) == to_home[here] - 1)
                )
        paths[u] = tuple(path)
    return paths


def _order_twins(
    mission: Mission, paths: Mapping[str, tuple[Point, ...]]
) -> dict[str, tuple[Point, ...]]:
    """Give UAVs with the same start their paths in lexicographic order.

    The planner's symmetry breaking keeps only such plans (``twin/2``, ``rank/2``:
    ranks follow coordinate order); swapping identical UAVs changes no metric.
    """
    groups: dict[Point, list[str]] = {}
    for u in mission.uavs:
        groups.setdefault(mission.position[u], []).append(u)
    ordered: dict[str, tuple[Point, ...]] = {}
    for group in groups.values():
        for u, path in zip(group, sorted(paths[u] for u in group), strict=True):
            ordered[u] = path
    return {u: ordered[u] for u in mission.uavs}


def _pad(path: tuple[Point, ...], length: int) -> tuple[Point, ...]:
    """The path over steps ``0..length``: cut after, or stay at its end."""
    if len(path) > length + 1:
        return path[: length + 1]
    return path + (path[-1],) * (length + 1 - len(path))
