"""The radio channel of one step: the links, their lengths, loss and capacity.

Links are those of the world model (docs/world-model.md): two up radio nodes
within the radio range. A message over a link of length ``d`` is lost with
probability ``(A + (B - A) * d / R) / 100`` for ``network loss A% to B%`` and
radio range ``R``. Each link carries at most ``bandwidth`` messages in each
direction per step (``None``: unlimited).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from uavdsl.model import Mission, NetworkSettings, Point, squared_distance

__all__ = ["UNLIMITED", "LOSSY", "Channel", "Radio", "loss_probability", "lossy_spots"]

UNLIMITED = 1 << 62
"""The capacity of a link when the bandwidth is unlimited (never reached in one step)."""


def loss_probability(settings: NetworkSettings, length: float, radio_range: int) -> float:
    """The loss of one message over a link of ``length``, linear from A% at 0 to B% at the range."""
    near, far = settings.loss_near, settings.loss_far
    share = min(length / radio_range, 1.0) if radio_range > 0 else 0.0
    return min(max((near + (far - near) * share) / 100.0, 0.0), 1.0)


class Channel:
    """The links of one step and what is left of each direction's capacity.

    Built by :meth:`Radio.channel`; ``pairs`` are the links as
    :func:`uavdsl.world.contact.linked_pairs` gives them (same pairs, same order).
    """

    def __init__(self, pairs, lengths, loss_of, band: int, order: dict[str, int]) -> None:
        self.pairs: tuple[tuple[str, str], ...] = pairs
        self.neighbours: dict[str, list[str]] = {}
        self.loss: dict[tuple[str, str], float] = {}
        self.capacity: dict[tuple[str, str], int] = {}
        for (a, b), length in zip(pairs, lengths, strict=True):
            p = loss_of(length)
            self.neighbours.setdefault(a, []).append(b)
            self.neighbours.setdefault(b, []).append(a)
            self.loss[(a, b)] = self.loss[(b, a)] = p
            self.capacity[(a, b)] = self.capacity[(b, a)] = band
        for ns in self.neighbours.values():
            ns.sort(key=order.__getitem__)


class Radio:
    """The channel model of a mission: fixed links computed once, UAV links per step."""

    def __init__(self, mission: Mission) -> None:
        self.mission = mission
        self.order = {n: i for i, n in enumerate(mission.radio_nodes)}
        self.fixed = (mission.base, *mission.relays)
        r = mission.radio_range
        self.r2 = r * r
        self.cell = max(r, 1)
        settings = mission.network
        self.band = UNLIMITED if settings.bandwidth is None else settings.bandwidth
        self._loss: dict[float, float] = {}
        self.grid: dict[tuple[int, int], list[str]] = {}
        for n in self.fixed:
            p = mission.position[n]
            self.grid.setdefault((p[0] // self.cell, p[1] // self.cell), []).append(n)
        self.fixed_pairs: list[tuple[str, str, float]] = []
        for n in self.fixed:
            for m in self._fixed_near(mission.position[n]):
                if self.order[n] < self.order[m]:
                    d2 = squared_distance(mission.position[n], mission.position[m])
                    self.fixed_pairs.append((n, m, math.sqrt(d2)))
        self._near: dict[Point, list[tuple[str, float]]] = {}

    def loss_of(self, length: float) -> float:
        p = self._loss.get(length)
        if p is None:
            p = self._loss[length] = loss_probability(
                self.mission.network, length, self.mission.radio_range
            )
        return p

    def _fixed_near(self, p: Point) -> list[str]:
        cx, cy = p[0] // self.cell, p[1] // self.cell
        where = self.mission.position
        return [
            n
            for gx in (cx - 1, cx, cx + 1)
            for gy in (cy - 1, cy, cy + 1)
            for n in self.grid.get((gx, gy), ())
            if squared_distance(p, where[n]) <= self.r2
        ]

    def _near_location(self, p: Point) -> list[tuple[str, float]]:
        found = self._near.get(p)
        if found is None:
            where = self.mission.position
            found = self._near[p] = [
                (n, math.sqrt(squared_distance(p, where[n]))) for n in self._fixed_near(p)
            ]
        return found

    def channel(self, uav_locations: Mapping[str, Point], up: frozenset[str]) -> Channel:
        """The links between up nodes when the UAVs stand at ``uav_locations``."""
        order = self.order
        found: list[tuple[str, str, float]] = [
            (a, b, d) for a, b, d in self.fixed_pairs if a in up and b in up
        ]
        uavs = [u for u in self.mission.uavs if u in up]
        at = {u: uav_locations.get(u, self.mission.position[u]) for u in uavs}
        for i, u in enumerate(uavs):
            p = at[u]
            for n, d in self._near_location(p):
                if n in up:
                    found.append((n, u, d))  # fixed nodes come before UAVs in the order
            for v in uavs[i + 1 :]:
                d2 = squared_distance(p, at[v])
                if d2 <= self.r2:
                    found.append((u, v, math.sqrt(d2)))
        found.sort(key=lambda x: (order[x[0]], order[x[1]]))
        pairs = tuple((a, b) for a, b, _ in found)
        return Channel(pairs, [d for _, _, d in found], self.loss_of, self.band, order)


LOSSY = 0.5
"""A link that loses at least this share of its messages is *lossy* for the agents' planning."""


def lossy_spots(mission: Mission, threshold: float = LOSSY) -> tuple[Point, ...]:
    """Locations within radio range of the base whose link to it is lossy (sorted).

    The agents plan as if they could not deliver their pictures to the base from
    these (``asp/transfer.lp``), so that one that saw a transfer fail moves
    closer. Empty when even a link of length 0 is lossy: then no place is better.
    """
    settings = mission.network
    r = mission.radio_range
    if loss_probability(settings, 0.0, r) >= threshold:
        return ()
    here = mission.position[mission.base]
    spots = []
    for p in mission.locations:
        d2 = squared_distance(p, here)
        if d2 <= r * r and loss_probability(settings, math.sqrt(d2), r) >= threshold:
            spots.append(p)
    return tuple(spots)
