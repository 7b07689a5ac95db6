"""Radio contact: who is linked and who is in contact, under each network model.

The radio (docs/world-model.md): radio nodes are the base, the relays and the UAVs; two
*up* nodes are *linked* when their squared distance is at most the squared
radio range, and *in contact* when a chain of links joins them. docs/world-model.md
names three models of the network that a planner may assume:

- ``aware``: the real radio, range and relays included (:class:`AwareNetwork`);
- ``optimistic``: every up node is in contact with every other;
- ``unaware``: no radio at all, except that a UAV standing at the base's
  location is in contact with the base (so UAVs at the base share through it).

Every model answers the same question, :meth:`NetworkModel.contact_groups`: the
partition of the radio nodes into groups of nodes in contact. This is the one
place where contact is computed; the picture rules and the simulator only
consume the groups.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections import defaultdict
from collections.abc import Iterable, Mapping
from typing import ClassVar, Literal

from uavdsl.model import Mission, Point, squared_distance

__all__ = [
    "NETWORK_MODELS",
    "NetworkName",
    "NetworkModel",
    "AwareNetwork",
    "OptimisticNetwork",
    "UnawareNetwork",
    "network_model",
    "contact_groups",
    "linked_pairs",
    "group_index",
]

NetworkName = Literal["aware", "optimistic", "unaware"]
NETWORK_MODELS: tuple[str, ...] = ("aware", "optimistic", "unaware")
"""The strategy names (docs/world-model.md), in documentation order."""

ContactGroups = tuple[frozenset[str], ...]


class _UnionFind:
    """Disjoint sets over ``0..n-1``; path halving, union by index keeps it deterministic."""

    def __init__(self, n: int) -> None:
        self.parent = list(range(n))

    def find(self, i: int) -> int:
        parent = self.parent
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    def union(self, i: int, j: int) -> None:
        ri, rj = self.find(i), self.find(j)
        if ri != rj:
            # The smaller index becomes the root, so results never depend on call order.
            if ri < rj:
                self.parent[rj] = ri
            else:
                self.parent[ri] = rj


class _PointGrid:
    """Points bucketed in cells one range wide: "who is within range of p" looks at 9 cells."""

    def __init__(self, items: Iterable[tuple[str, Point]], reach: int) -> None:
        self.cell = max(reach, 1)
        self.r2 = reach * reach
        self.buckets: dict[tuple[int, int], list[tuple[str, Point]]] = defaultdict(list)
        for name, p in items:
            self.buckets[(p[0] // self.cell, p[1] // self.cell)].append((name, p))

    def within(self, p: Point) -> list[str]:
        """Names of the points whose squared distance to ``p`` is at most the squared range."""
        cx, cy = p[0] // self.cell, p[1] // self.cell
        found = []
        for gx in (cx - 1, cx, cx + 1):
            for gy in (cy - 1, cy, cy + 1):
                for name, q in self.buckets.get((gx, gy), ()):
                    if squared_distance(p, q) <= self.r2:
                        found.append(name)
        return found


def _ordered_groups(mission: Mission, groups: Iterable[Iterable[str]]) -> ContactGroups:
    """Groups in the order of their first member in ``mission.radio_nodes`` (deterministic)."""
    order = {n: i for i, n in enumerate(mission.radio_nodes)}
    frozen = [frozenset(g) for g in groups]
    return tuple(sorted(frozen, key=lambda g: min(order[n] for n in g)))


def _singletons(nodes: Iterable[str]) -> list[frozenset[str]]:
    return [frozenset((n,)) for n in nodes]


def group_index(groups: ContactGroups) -> dict[str, frozenset[str]]:
    """Map every node to the group it belongs to."""
    return {n: g for g in groups for n in g}


def _node_positions(mission: Mission, uav_locations: Mapping[str, Point]) -> dict[str, Point]:
    """Where every radio node is: fixed nodes at their declaration, UAVs where they are now."""
    unknown = set(uav_locations) - set(mission.uavs)
    if unknown:
        raise ValueError(f"not UAVs of mission {mission.name}: {sorted(unknown)}")
    where = {n: mission.position[n] for n in (mission.base, *mission.relays)}
    for u in mission.uavs:
        where[u] = uav_locations.get(u, mission.position[u])
    return where


def linked_pairs(
    mission: Mission, uav_locations: Mapping[str, Point], up: frozenset[str] | None = None
) -> tuple[tuple[str, str], ...]:
    """The real radio links at one step: pairs of up nodes within the radio range.

    Each pair is ordered as the nodes appear in ``mission.radio_nodes``; pairs are
    sorted the same way. The simulator's unreliable transfers travel over these.
    """
    where = _node_positions(mission, uav_locations)
    live = [n for n in mission.radio_nodes if up is None or n in up]
    order = {n: i for i, n in enumerate(mission.radio_nodes)}
    grid = _PointGrid(((n, where[n]) for n in live), mission.radio_range)
    pairs = set()
    for n in live:
        for m in grid.within(where[n]):
            if order[n] < order[m]:
                pairs.add((n, m))
    return tuple(sorted(pairs, key=lambda pq: (order[pq[0]], order[pq[1]])))


class NetworkModel(ABC):
    """One model of the network: partitions the radio nodes into groups in contact.

    ``up`` is the set of radio nodes whose radio works (``None``: all of them).
    A node that is down is in contact with nobody: it forms a group of its own,
    so every radio node appears in exactly one group.
    """

    name: ClassVar[str]

    def __init__(self, mission: Mission) -> None:
        self.mission = mission

    @abstractmethod
    def contact_groups(
        self, uav_locations: Mapping[str, Point], up: frozenset[str] | None = None
    ) -> ContactGroups:
        """The groups of nodes in contact when the UAVs stand at ``uav_locations``.

        UAVs missing from ``uav_locations`` are at their start location.
        """


class AwareNetwork(NetworkModel):
    """The real radio (docs/world-model.md): links within the radio range, contact through chains.

    The base and the relays never move, so their links are computed once per set
    of up fixed nodes; a step then only adds the UAVs, each joined to the fixed
    components it reaches (cached per location) and to the UAVs it reaches.
    """

    name = "aware"

    def __init__(self, mission: Mission) -> None:
        super().__init__(mission)
        self._fixed = (mission.base, *mission.relays)
        self._grid = _PointGrid(
            ((n, mission.position[n]) for n in self._fixed), mission.radio_range
        )
        self._r2 = mission.radio_range * mission.radio_range
        self._static: dict[frozenset[str], tuple[dict[str, int], list[frozenset[str]]]] = {}
        self._reach: dict[tuple[Point, frozenset[str]], tuple[int, ...]] = {}

    def _fixed_components(
        self, up_fixed: frozenset[str]
    ) -> tuple[dict[str, int], list[frozenset[str]]]:
        """Components of the up fixed nodes among themselves: node -> component, components."""
        cached = self._static.get(up_fixed)
        if cached is not None:
            return cached
        live = [n for n in self._fixed if n in up_fixed]
        index = {n: i for i, n in enumerate(live)}
        sets = _UnionFind(len(live))
        for n in live:
            for m in self._grid.within(self.mission.position[n]):
                if m in index:
                    sets.union(index[n], index[m])
        members: dict[int, list[str]] = defaultdict(list)
        for n in live:
            members[sets.find(index[n])].append(n)
        components = [frozenset(ms) for _, ms in sorted(members.items())]
        component_of = {n: c for c, ms in enumerate(components) for n in ms}
        self._static[up_fixed] = (component_of, components)
        return component_of, components

    def _components_reached(self, p: Point, up_fixed: frozenset[str]) -> tuple[int, ...]:
        """The fixed components that a UAV at ``p`` is linked to."""
        key = (p, up_fixed)
        cached = self._reach.get(key)
        if cached is None:
            component_of, _ = self._fixed_components(up_fixed)
            cached = tuple(sorted({component_of[n] for n in self._grid.within(p) if n in up_fixed}))
            self._reach[key] = cached
        return cached

    def contact_groups(
        self, uav_locations: Mapping[str, Point], up: frozenset[str] | None = None
    ) -> ContactGroups:
        mission = self.mission
        where = _node_positions(mission, uav_locations)
        up_fixed = frozenset(n for n in self._fixed if up is None or n in up)
        _, components = self._fixed_components(up_fixed)
        live_uavs = [u for u in mission.uavs if up is None or u in up]
        # Items 0..k-1 are the fixed components, k.. the up UAVs.
        k = len(components)
        sets = _UnionFind(k + len(live_uavs))
        for i, u in enumerate(live_uavs):
            for c in self._components_reached(where[u], up_fixed):
                sets.union(k + i, c)
            for j in range(i):
                if squared_distance(where[u], where[live_uavs[j]]) <= self._r2:
                    sets.union(k + i, k + j)
        members: dict[int, set[str]] = defaultdict(set)
        for c, component in enumerate(components):
            members[sets.find(c)].update(component)
        for i, u in enumerate(live_uavs):
            members[sets.find(k + i)].add(u)
        down = [n for n in mission.radio_nodes if up is not None and n not in up]
        return _ordered_groups(mission, [*members.values(), *_singletons(down)])


class OptimisticNetwork(NetworkModel):
    """The "network constantly available" plan: all up nodes are in one group."""

    name = "optimistic"

    def contact_groups(
        self, uav_locations: Mapping[str, Point], up: frozenset[str] | None = None
    ) -> ContactGroups:
        _node_positions(self.mission, uav_locations)  # validates the UAV names
        nodes = self.mission.radio_nodes
        live = [n for n in nodes if up is None or n in up]
        down = [n for n in nodes if up is not None and n not in up]
        return _ordered_groups(self.mission, ([live] if live else []) + _singletons(down))


class UnawareNetwork(NetworkModel):
    """The "fly back home" plan: only a UAV at the base's location is in contact with the base.

    Contact is still an equivalence (docs/world-model.md), so two UAVs that both stand
    at the base share through it; UAVs anywhere else, even together, share
    nothing, and relays take no part.
    """

    name = "unaware"

    def contact_groups(
        self, uav_locations: Mapping[str, Point], up: frozenset[str] | None = None
    ) -> ContactGroups:
        mission = self.mission
        where = _node_positions(mission, uav_locations)
        home = mission.position[mission.base]
        base_up = up is None or mission.base in up
        at_home = [
            u for u in mission.uavs if base_up and where[u] == home and (up is None or u in up)
        ]
        home_group = [mission.base, *at_home]
        others = [n for n in mission.radio_nodes if n not in home_group]
        return _ordered_groups(mission, [home_group, *_singletons(others)])


_MODELS: dict[str, type[NetworkModel]] = {
    cls.name: cls for cls in (AwareNetwork, OptimisticNetwork, UnawareNetwork)
}


def network_model(mission: Mission, name: str) -> NetworkModel:
    """The network model called ``name`` (a strategy of docs/world-model.md) for ``mission``."""
    try:
        return _MODELS[name](mission)
    except KeyError:
        raise ValueError(
            f"unknown network model {name!r}; expected one of {', '.join(NETWORK_MODELS)}"
        ) from None


def contact_groups(
    mission: Mission,
    uav_locations: Mapping[str, Point],
    up: frozenset[str] | None = None,
    model: str = "aware",
) -> ContactGroups:
    """One-shot form of :meth:`NetworkModel.contact_groups`; build the model once in loops."""
    return network_model(mission, model).contact_groups(uav_locations, up)
