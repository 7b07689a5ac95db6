"""The radio channel of one step: the links, their lengths, loss and capacity.

Links are those of spec section 3 (two up radio nodes within the radio range).
A message over a link of length ``d`` is lost with probability
``(A + (B - A) * d / R) / 100`` for ``network loss A% to B%`` and radio range
``R``. Each link carries at most ``bandwidth`` messages in each direction per
step (``None``: unlimited).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from uavdsl.model import Mission, NetworkSettings, Point, squared_distance
from uavdsl.world.network import linked_pairs

__all__ = ["UNLIMITED", "LOSSY", "Link", "Channel", "loss_probability", "lossy_spots"]

UNLIMITED = 1 << 62
"""The capacity of a link when the bandwidth is unlimited (never reached in one step)."""


def loss_probability(settings: NetworkSettings, length: float, radio_range: int) -> float:
    """The loss of one message over a link of ``length``, linear from A% at 0 to B% at the range."""
    near, far = settings.loss_near, settings.loss_far
    share = min(length / radio_range, 1.0) if radio_range > 0 else 0.0
    return min(max((near + (far - near) * share) / 100.0, 0.0), 1.0)


@dataclass(frozen=True)
class Link:
    """One radio link, both directions: ``a`` before ``b`` in the mission's radio-node order."""

    a: str
    b: str
    length: float
    loss: float


class Channel:
    """The links of one step and what is left of each direction's capacity."""

    def __init__(
        self,
        mission: Mission,
        uav_locations: Mapping[str, Point],
        up: frozenset[str],
    ) -> None:
        settings = mission.network
        self.pairs = linked_pairs(mission, uav_locations, up)
        where = {n: mission.position[n] for n in (mission.base, *mission.relays)}
        where.update({u: uav_locations.get(u, mission.position[u]) for u in mission.uavs})
        self.links: list[Link] = []
        self.neighbours: dict[str, list[str]] = {}
        self.loss: dict[tuple[str, str], float] = {}
        self.capacity: dict[tuple[str, str], int] = {}
        band = UNLIMITED if settings.bandwidth is None else settings.bandwidth
        order = {n: i for i, n in enumerate(mission.radio_nodes)}
        for a, b in self.pairs:
            length = math.sqrt(squared_distance(where[a], where[b]))
            p = loss_probability(settings, length, mission.radio_range)
            self.links.append(Link(a, b, length, p))
            for x, y in ((a, b), (b, a)):
                self.neighbours.setdefault(x, []).append(y)
                self.loss[(x, y)] = p
                self.capacity[(x, y)] = band
        for ns in self.neighbours.values():
            ns.sort(key=order.__getitem__)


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
