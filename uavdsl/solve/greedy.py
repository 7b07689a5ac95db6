"""A constructive plan in plain Python: greedy target tours, then back into contact.

The planner's search can take long to find any plan on large missions (many
UAVs, targets spread over hundreds of locations). This module builds one
plan quickly and without a solver: targets are handed out one at a time to the
UAV that can add them to its tour at the least cost (the tour's finish time,
including the way back), each UAV flies its tour along shortest paths (BFS over
``mission.neighbours``) and then back to where its pictures reach the base
(strategy ``aware``: the nearest location in contact with the base's fixed
network; ``unaware``: the base's location; ``optimistic``: nowhere, a picture
arrives when taken).

Under ``aware`` with two UAVs or more, a second construction makes one UAV a
*bridge*: it flies to a location at the edge of the base's network and stays
there, so that every location within its radio range is in contact with the
base too, and the other UAVs tour the targets and fly back into that larger
area. This is the paper's point (a UAV as a radio relay for the others); on
the bench's generated missions it shortens the first plan by up to 4 steps
(docs/performance.md).

Every plan is measured by the world model (:func:`uavdsl.world.evaluate`), so
its metrics are exact, and the best one is returned. It is a first answer and
a guide for the solver (:mod:`uavdsl.solve.planner`), never a claim of
optimality.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from uavdsl.model import Mission, Point, pairs_within

__all__ = ["GreedyPlan", "greedy_plan"]


@dataclass(frozen=True)
class GreedyPlan:
    """Paths per UAV (steps ``0..length``) and the metrics the world model gives them."""

    paths: Mapping[str, tuple[Point, ...]]
    length: int
    staleness: int


def greedy_plan(
    mission: Mission, strategy: str = "aware", *, bridges: bool = True
) -> GreedyPlan | None:
    """The best of a few greedy constructions, or ``None`` when none reaches the goal.

    ``bridges=False`` leaves out the bridge construction (the plans of the
    tours alone: what benchmarks that need a fixed workload pin). Deterministic:
    ties are broken by declaration order and sorted coordinates.
    """
    from uavdsl.checks.lint import base_contact_locations, earliest_arrival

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
    sites = sorted({mission.position[t] for t in mission.targets})
    starts = {u: mission.position[u] for u in mission.uavs}
    trees = {p: earliest_arrival(mission, [p]) for p in sorted({*sites, *starts.values()})}
    to_home = earliest_arrival(mission, sorted(home)) if home is not None else None
    candidates: list[dict[str, tuple[Point, ...]]] = []
    for weight in (1, 2, 0):
        assigned = _assign(mission.uavs, sites, starts, trees, _back(sites, to_home), weight)
        if assigned is not None:
            candidates.append(_fly(mission.neighbours, starts, assigned[0], trees, to_home))
    several = len(mission.uavs) > 1
    if bridges and several and strategy == "aware" and home is not None and to_home is not None:
        candidates += _bridged(mission, home, to_home, sites, starts, trees)
    best: GreedyPlan | None = None
    for paths in candidates:
        candidate = _measured(mission, paths, strategy)
        if candidate is not None and (
            best is None or (candidate.length, candidate.staleness) < (best.length, best.staleness)
        ):
            best = candidate
    return best


_BRIDGES_MEASURED = 12
"""Bridge placements measured by the world model, the best by their estimated makespan.

The estimate (the tours' finish times, the bridge's arrival) ignores when the
bridge arrives relative to the others and what they share on the way, so a
few are measured exactly. On the bench's generated missions (25 to 900
locations) the best of 12 is the best of all placements, measured one by one;
the best of 6 missed it once (144 locations: 23 steps against 22)."""


def _bridged(
    mission: Mission,
    home: frozenset[Point],
    to_home: Mapping[Point, int],
    sites: list[Point],
    starts: Mapping[str, Point],
    trees: Mapping[Point, dict[Point, int]],
) -> list[dict[str, tuple[Point, ...]]]:
    """Plans in which one UAV parks at the edge of the base's network as a radio bridge.

    A UAV standing at a location in contact with the base puts every location
    within its radio range in contact too. Each placement at the edge of the
    base's network (a location some of whose radio neighbours are outside it)
    is tried with each UAV as the bridge (one per start: UAVs starting together
    are interchangeable); the others' tours end in the larger area.
    """
    from uavdsl.checks.lint import earliest_arrival

    locations = sorted(mission.locations)
    radio: dict[Point, set[Point]] = {p: {p} for p in locations}
    for i, j in pairs_within(locations, mission.radio_range):
        radio[locations[i]].add(locations[j])
        radio[locations[j]].add(locations[i])
    parks = [p for p in sorted(home) if not radio[p] <= home]
    bridge_uavs = list({starts[u]: u for u in mission.uavs}.values())
    estimated: list[tuple[tuple[int, int, int, Point], str, Point, dict[str, list[Point]]]] = []
    for bridge in bridge_uavs:
        others = [u for u in mission.uavs if u != bridge]
        to_bridge = earliest_arrival(mission, [starts[bridge]])
        for park in parks:
            if park not in to_bridge:
                continue
            # Steps from each site back into the larger area (a site's tree gives
            # its distance to every location), without a search per placement.
            back = {}
            for site in sites:
                steps = [trees[site][q] for q in radio[park] if q in trees[site]]
                back[site] = min([*steps, to_home.get(site, _FAR)])
            if all(back[site] == to_home.get(site, _FAR) for site in sites):
                continue  # no picture gets home sooner: only a UAV fewer for the tours
            for weight in (1, 2, 0):
                assigned = _assign(others, sites, starts, trees, back, weight)
                if assigned is None:
                    continue
                tours, makespan = assigned
                key = (max(makespan, to_bridge[park]), weight, mission.uavs.index(bridge), park)
                estimated.append((key, bridge, park, tours))
    estimated.sort(key=lambda e: e[0])
    plans = []
    for _, bridge, park, tours in estimated[:_BRIDGES_MEASURED]:
        to_area = earliest_arrival(mission, sorted(home | radio[park]))
        paths = _fly(mission.neighbours, starts, tours, trees, to_area)
        paths[bridge] = _descend(
            mission.neighbours, [starts[bridge]], earliest_arrival(mission, [park])
        )
        plans.append({u: paths[u] for u in mission.uavs})
    return plans


def _measured(
    mission: Mission, paths: Mapping[str, tuple[Point, ...]], strategy: str
) -> GreedyPlan | None:
    """The plan cut at the horizon and measured by the world model; ``None`` if it fails."""
    from uavdsl.world import evaluate

    horizon_paths = {u: p[: mission.horizon + 1] for u, p in paths.items()}
    metrics = evaluate(mission, horizon_paths, strategy).metrics
    if metrics.length is None:
        return None
    length = metrics.length
    return GreedyPlan(
        paths=_order_twins(mission, {u: _pad(p, length) for u, p in horizon_paths.items()}),
        length=length,
        staleness=metrics.staleness or 0,
    )


def _assign(
    uavs: Sequence[str],
    sites: list[Point],
    starts: Mapping[str, Point],
    trees: Mapping[Point, dict[Point, int]],
    back: Mapping[Point, int],
    weight: int,
) -> tuple[dict[str, list[Point]], int] | None:
    """Cheapest insertion at tour ends: minimize (makespan, weight * added steps).

    ``back`` gives the steps from each site to where its picture reaches the
    base. Returns the tours of ``uavs`` and their makespan (the last finish,
    the way back included), or ``None`` when some site is out of every UAV's
    reach.
    """
    tours: dict[str, list[Point]] = {u: [] for u in uavs}
    time = {u: 0 for u in uavs}
    left = list(sites)

    def finish(u: str) -> int:
        return time[u] + back[tours[u][-1]] if tours[u] else 0

    while left:
        choice = None
        # The others' latest finish, for each UAV: the latest overall, or the
        # second latest for the UAV that finishes last.
        ranked = sorted(((finish(u), i) for i, u in enumerate(uavs)), reverse=True)
        latest, last = ranked[0]
        runner_up = ranked[1][0] if len(ranked) > 1 else 0
        for site in left:
            for rank, u in enumerate(uavs):
                end = tours[u][-1] if tours[u] else starts[u]
                d = trees[end].get(site) if end in trees else None
                if d is None:
                    continue
                done = time[u] + d + back[site]
                span = max(done, runner_up if rank == last else latest)
                key = (span, weight * d + done, rank, site)
                if choice is None or key < choice[0]:
                    choice = (key, u, site, d)
        if choice is None:
            return None
        _, u, site, d = choice
        tours[u].append(site)
        time[u] += d
        left.remove(site)
    return tours, max(finish(u) for u in uavs)


_FAR = 10**6
"""Steps back from a site whose pictures can never reach the base: the tour is never chosen."""


def _back(sites: Sequence[Point], to_home: Mapping[Point, int] | None) -> dict[Point, int]:
    """Steps from each site to where its picture reaches the base (0: when it is taken)."""
    return {p: 0 if to_home is None else to_home.get(p, _FAR) for p in sites}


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
            path = list(_descend(neighbours, path, trees[site]))
        if to_home is not None and tour:
            path = list(_descend(neighbours, path, to_home))
        paths[u] = tuple(path)
    return paths


def _descend(
    neighbours: Mapping[Point, Sequence[Point]], path: list[Point], dist: Mapping[Point, int]
) -> tuple[Point, ...]:
    """``path`` continued down ``dist`` (steps to some goal) until it stands on a goal.

    Each step goes to the smallest neighbour one step closer: deterministic.
    """
    path = list(path)
    while dist.get(path[-1], 0) > 0:
        here = path[-1]
        path.append(min(q for q in neighbours[here] if dist.get(q, -1) == dist[here] - 1))
    return tuple(path)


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
