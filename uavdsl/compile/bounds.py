"""Proven lower bounds on the mission length, from shortest paths (no solving).

The planner tries horizons upwards and stops at the first one with a plan, so
every horizon below the optimum must be refuted. A horizon below a proven
lower bound is refuted by one constraint instead of by search; the closer the
bound, the fewer hard refutations are left. Every bound here is a relaxation
of the real problem (docs/world-model.md), so it can never exceed the optimal
length -- ``tests/compile/test_bounds.py`` checks that against the exhaustive
search. The per-target graph bounds are the front end's lint
(:func:`uavdsl.checks.lint.delivery_bounds`), reused, not rewritten.

Two arguments, both from "a UAV moves one neighbour per step":

* **per target** (lint): some UAV must stand at the target (``taken``), and
  the picture must then reach the base (``received``): under ``aware`` lint's
  bound (a single UAV must also fly back into radio contact); under
  ``unaware`` the UAV that took it must fly it to the base's location itself
  (no sharing between UAVs); under ``optimistic`` it arrives when taken.
* **pigeonhole over targets**: with ``k`` UAVs, among any ``k + 1`` targets
  two are visited by the same UAV, which then needs at least
  ``min(d(u, a) + D(a, b), d(u, b) + D(b, a))`` steps to have visited both
  (``d`` from the UAV's start, ``D`` between targets); under ``unaware`` it
  must still fly the second one home, and with a single UAV under ``aware``
  back into contact. The bound is the largest such value over all
  ``(k + 1)``-subsets: a max-min clique search, small for the target counts
  of real missions, with a work budget past which the weaker per-target bound
  is used alone (still sound).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from itertools import combinations

from uavdsl.checks.lint import base_contact_locations, delivery_bounds, earliest_arrival
from uavdsl.model import Mission, Point

__all__ = ["length_lower_bound", "pigeonhole_bound"]

_CLIQUE_BUDGET = 200_000
"""Search nodes per threshold tried before the pigeonhole bound gives up (sound: weaker)."""


def length_lower_bound(mission: Mission, strategy: str) -> int | None:
    """A lower bound on the length of every plan under ``strategy``; ``None`` if none can succeed.

    ``None`` means some target cannot be reached, or (``aware``/``unaware``) its
    picture can never get to the base.
    """
    starts = {u: earliest_arrival(mission, [mission.position[u]]) for u in mission.uavs}
    reach = earliest_arrival(mission, [mission.position[u] for u in mission.uavs])
    sites = [mission.position[t] for t in mission.targets]
    if any(p not in reach for p in sites):
        return None
    home = mission.position[mission.base]
    tail: dict[Point, int] = {}
    if strategy == "unaware":
        back = earliest_arrival(mission, [home])
        if any(p not in back for p in sites):
            return None
        tail = {p: back[p] for p in sites}
        per_target = [reach[p] + back[p] for p in sites]
    elif strategy == "aware":
        received = delivery_bounds(mission, reach).received
        if any(t not in received for t in mission.targets):
            return None
        per_target = [received[t] for t in mission.targets]
        if len(mission.uavs) == 1:
            to_contact = earliest_arrival(mission, base_contact_locations(mission))
            tail = {p: to_contact[p] for p in sites}
    else:
        per_target = [reach[p] for p in sites]
    bound = max(per_target, default=0)
    return max(bound, pigeonhole_bound(mission, list(starts.values()), sites, tail))


def pigeonhole_bound(
    mission: Mission,
    starts: Sequence[Mapping[Point, int]],
    sites: Sequence[Point],
    tail: Mapping[Point, int],
) -> int:
    """Max over ``(k + 1)``-subsets of sites of the least cost of one UAV visiting two of them.

    ``starts``: each UAV's distances from its start; ``tail``: steps still
    needed after the second visit (0 where missing). Returns 0 when there are
    no more distinct sites than UAVs.
    """
    distinct = sorted(set(sites))
    k = len(starts)
    if k == 0 or len(distinct) <= k:
        return 0
    between = {p: earliest_arrival(mission, [p]) for p in distinct}

    def pair_cost(a: Point, b: Point) -> int | None:
        best = None
        for d in starts:
            for first, second in ((a, b), (b, a)):
                if first in d and second in between[first]:
                    cost = d[first] + between[first][second] + tail.get(second, 0)
                    best = cost if best is None else min(best, cost)
        return best

    n = len(distinct)
    weight: dict[tuple[int, int], int] = {}
    for i, j in combinations(range(n), 2):
        cost = pair_cost(distinct[i], distinct[j])
        if cost is None:  # no UAV can visit both: they go to different UAVs
            cost = 1 << 30
        weight[(i, j)] = cost
    values = sorted(set(weight.values()))
    # Largest threshold with a (k+1)-clique all of whose pairs cost >= threshold.
    lo, hi = 0, len(values) - 1
    found = 0
    while lo <= hi:
        mid = (lo + hi) // 2
        if _has_clique(n, k + 1, lambda i, j, th=values[mid]: weight[(i, j)] >= th):
            found = values[mid]
            lo = mid + 1
        else:
            hi = mid - 1
    return found if found < (1 << 30) else 0


def _has_clique(n: int, size: int, edge) -> bool:
    """Whether ``size`` of ``n`` vertices are pairwise joined; False when over budget (sound)."""
    adjacent = [[j for j in range(n) if j != i and edge(min(i, j), max(i, j))] for i in range(n)]
    budget = [_CLIQUE_BUDGET]

    def extend(chosen: int, candidates: list[int]) -> bool:
        if chosen == size:
            return True
        if chosen + len(candidates) < size:
            return False
        for idx, v in enumerate(candidates):
            budget[0] -= 1
            if budget[0] < 0:
                return False
            rest = [w for w in candidates[idx + 1 :] if w in adjacent_set[v]]
            if extend(chosen + 1, rest):
                return True
        return False

    adjacent_set = [set(a) for a in adjacent]
    return extend(0, list(range(n)))
