"""Pictures (docs/world-model.md): taking them at targets and sharing them within contact groups.

These two functions are the one place where pictures move. The ideal network of
the planner shares everything within a contact group at once (:func:`share`);
the simulator's unreliable network (docs/agents.md) replaces :func:`share` and
keeps :func:`take_pictures`.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from uavdsl.model import Mission, Point

__all__ = ["Holdings", "target_sites", "take_pictures", "share", "no_pictures"]

Holdings = Mapping[str, frozenset[str]]
"""Which pictures (target names) each radio node holds."""


def target_sites(mission: Mission) -> dict[Point, frozenset[str]]:
    """The targets standing at each location (several targets may share one)."""
    found: dict[Point, set[str]] = {}
    for t in mission.targets:
        found.setdefault(mission.position[t], set()).add(t)
    return {p: frozenset(ts) for p, ts in found.items()}


def no_pictures(mission: Mission) -> dict[str, frozenset[str]]:
    """Holdings before step 0: nobody holds anything."""
    return {n: frozenset() for n in mission.radio_nodes}


def take_pictures(
    holdings: Holdings,
    uav_locations: Mapping[str, Point],
    sites: Mapping[Point, frozenset[str]],
    cameras: Iterable[str] | None = None,
) -> dict[str, frozenset[str]]:
    """Every UAV with a working camera adds the targets at its location to what it holds.

    ``sites`` is :func:`target_sites` of the mission (computed once by the caller);
    ``cameras`` are the UAVs able to take pictures (``None``: every UAV in
    ``uav_locations``); a lost UAV (docs/agents.md) takes none. Nodes never lose
    pictures.
    """
    taking = uav_locations if cameras is None else cameras
    result = dict(holdings)
    for u in taking:
        seen = sites.get(uav_locations[u])
        if seen:
            result[u] = result[u] | seen
    return result


def share(holdings: Holdings, groups: Iterable[frozenset[str]]) -> dict[str, frozenset[str]]:
    """Ideal sharing: every node ends up with every picture held anywhere in its group."""
    result = dict(holdings)
    for group in groups:
        if len(group) > 1:
            pooled = frozenset().union(*(holdings[n] for n in group))
            for n in group:
                result[n] = pooled
    return result
