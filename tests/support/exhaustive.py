"""An exhaustive optimal planner for TINY missions: the reference the ASP planner is tested against.

It searches breadth-first over the joint positions of all UAVs, step by step,
applying the picture rules of :mod:`uavdsl.world` (the same contact groups and
sharing that :func:`uavdsl.world.metrics.evaluate` uses), and returns the
lexicographically optimal value for the objectives. No pruning that could be
wrong: two partial plans are merged only when everything that their futures
depend on is equal (positions, every node's pictures, and when each picture
not yet at the base was taken); of those the one with less staleness so far
is kept. The winning paths are then re-measured with ``evaluate`` and the
value is checked against that measurement.

Limits: meant for one or two UAVs, up to ~8 locations and a horizon up to
~8. The number of joint moves per state is the product over UAVs of
(1 + neighbours), so it grows exponentially with the UAVs; the search raises
:class:`SearchTooLarge` past ``max_states`` states in one step instead of
running for hours.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from itertools import product

from uavdsl.model import Mission, Point
from uavdsl.plan import Metrics
from uavdsl.world.contact import network_model
from uavdsl.world.metrics import advance, evaluate
from uavdsl.world.pictures import no_pictures, target_sites

__all__ = ["SearchTooLarge", "ExhaustiveResult", "best_plan", "best_metrics"]

OBJECTIVE_ORDERS = (("length", "staleness"), ("staleness", "length"))


class SearchTooLarge(RuntimeError):
    """The mission is too big for exhaustive search; use a smaller one in the test."""


@dataclass(frozen=True)
class ExhaustiveResult:
    """An optimal plan: its value in objective order, its paths, and ``evaluate``'s metrics."""

    value: tuple[int, int]
    paths: dict[str, tuple[Point, ...]]
    metrics: Metrics


# A search state: UAV positions, each radio node's pictures, and for every target
# not yet at the base the step it was taken (-1: not yet).
_Key = tuple[tuple[Point, ...], tuple[frozenset[str], ...], tuple[int, ...]]


def best_plan(
    mission: Mission,
    model: str = "aware",
    objectives: Sequence[str] | None = None,
    *,
    max_states: int = 200_000,
) -> ExhaustiveResult | None:
    """The optimal plan under network ``model``, or ``None`` if no plan reaches the goal.

    ``objectives`` default to the mission's; the result's ``value`` lists the
    objectives' values in that order. Among equally good plans the first one
    found is returned (moves are tried in ``mission.neighbours`` order, staying
    first), so the result is deterministic.
    """
    order = tuple(objectives or mission.objectives)
    if order not in OBJECTIVE_ORDERS:
        raise ValueError(f"objectives must be one of {OBJECTIVE_ORDERS}, got {order}")
    network = network_model(mission, model)
    sites = target_sites(mission)
    nodes, uavs, targets = mission.radio_nodes, mission.uavs, mission.targets
    moves = {p: (p, *mission.neighbours[p]) for p in mission.locations}

    def step_to(
        step: int, positions: tuple[Point, ...], holdings: dict, pending: tuple[int, ...]
    ) -> tuple[_Key, int, bool]:
        """Apply one step's picture rules; return the new key, staleness gained, goal reached."""
        _, after = advance(network, holdings, dict(zip(uavs, positions, strict=True)), sites)
        held = frozenset().union(*(after[u] for u in uavs))
        at_base = after[mission.base]
        gained, new_pending = 0, []
        for t, taken in zip(targets, pending, strict=True):
            if taken == -1 and t in held:
                taken = step
            if t in at_base:
                if taken != -2:
                    gained += step - taken
                taken = -2  # delivered: nothing about t matters any more
            new_pending.append(taken)
        key = (positions, tuple(after[n] for n in nodes), tuple(new_pending))
        return key, gained, len(at_base) == len(targets)

    start = tuple(mission.position[u] for u in uavs)
    empty = no_pictures(mission)
    key0, stale0, goal0 = step_to(0, start, empty, tuple(-1 for _ in targets))
    # levels[s] maps a key to (staleness so far, parent key at s-1).
    levels: list[dict[_Key, tuple[int, _Key | None]]] = [{key0: (stale0, None)}]
    best: tuple[int, int, _Key] | None = (0, stale0, key0) if goal0 else None
    for step in range(1, mission.horizon + 1):
        if best is not None and order[0] == "length":
            break
        frontier: dict[_Key, tuple[int, _Key | None]] = {}
        for key, (stale, _) in levels[-1].items():
            if _is_goal(key):
                continue
            if best is not None and stale >= best[1]:
                continue  # staleness first: it only grows, and later goals are longer
            positions, held, pending = key
            holdings = dict(zip(nodes, held, strict=True))
            for joint in product(*(moves[p] for p in positions)):
                new_key, gained, _ = step_to(step, joint, holdings, pending)
                total = stale + gained
                known = frontier.get(new_key)
                if known is None or total < known[0]:
                    frontier[new_key] = (total, key)
            if len(frontier) > max_states:
                raise SearchTooLarge(f"more than {max_states} states at step {step}")
        levels.append(frontier)
        for key, (stale, _) in frontier.items():
            if _is_goal(key) and (best is None or _better(order, step, stale, best)):
                best = (step, stale, key)
    if best is None:
        return None
    length, staleness, key = best
    paths = _paths(levels, length, key, uavs)
    metrics = evaluate(mission, paths, model).metrics
    if (metrics.length, metrics.staleness) != (length, staleness):
        raise AssertionError(
            f"search found ({length}, {staleness}) but evaluate measures "
            f"({metrics.length}, {metrics.staleness}) for {paths}"
        )
    value = (length, staleness) if order[0] == "length" else (staleness, length)
    return ExhaustiveResult(value=value, paths=paths, metrics=metrics)


def best_metrics(
    mission: Mission, model: str = "aware", objectives: Sequence[str] | None = None
) -> tuple[int, int] | None:
    """The optimal value in objective order, e.g. ``(length, staleness)``; ``None``: no plan."""
    result = best_plan(mission, model, objectives)
    return None if result is None else result.value


def _is_goal(key: _Key) -> bool:
    return all(taken == -2 for taken in key[2])


def _better(order: tuple[str, ...], step: int, stale: int, best: tuple[int, int, _Key]) -> bool:
    if order[0] == "length":
        return (step, stale) < (best[0], best[1])
    return (stale, step) < (best[1], best[0])


def _paths(
    levels: list[dict[_Key, tuple[int, _Key | None]]],
    last: int,
    key: _Key,
    uavs: tuple[str, ...],
) -> dict[str, tuple[Point, ...]]:
    """Walk the parent pointers back from the goal state at step ``last``."""
    joint: list[tuple[Point, ...]] = []
    current: _Key | None = key
    for step in range(last, -1, -1):
        assert current is not None
        joint.append(current[0])
        current = levels[step][current][1]
    joint.reverse()
    return {u: tuple(positions[i] for positions in joint) for i, u in enumerate(uavs)}
