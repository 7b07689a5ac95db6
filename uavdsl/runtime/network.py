"""The simulated network: the one replaceable place where pictures travel over radio.

The ground truth (:mod:`uavdsl.runtime.truth`) takes the pictures and then asks
a :class:`SimulatedNetwork` to move them between radio nodes for one step. Two
layers satisfy the interface:

- :class:`IdealNetwork` (the default): the ideal network of spec section 3,
  with the contact groups and picture sharing of :mod:`uavdsl.world` (every
  node gets every picture held in its contact group, at once);
- the unreliable network of spec section 6 (lossy, limited, competing traffic)
  plugs in here later: same method, seeded by ``seed``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol

from uavdsl.model import Mission, Point
from uavdsl.world.network import AwareNetwork, linked_pairs
from uavdsl.world.pictures import Holdings, share

__all__ = ["Exchange", "SimulatedNetwork", "IdealNetwork"]


@dataclass(frozen=True)
class Exchange:
    """The outcome of one step of radio: links up, contact groups, and the new holdings."""

    links: tuple[tuple[str, str], ...]
    groups: tuple[frozenset[str], ...]
    holdings: Mapping[str, frozenset[str]]


class SimulatedNetwork(Protocol):
    """Moves pictures between radio nodes for one step of the simulation."""

    def exchange(
        self,
        step: int,
        uav_locations: Mapping[str, Point],
        up: frozenset[str],
        holdings: Holdings,
    ) -> Exchange:
        """Links, contact groups and holdings after the radio traffic of ``step``."""
        ...


class IdealNetwork:
    """Spec section 3's network: contact through chains of links, everything shared at once."""

    def __init__(self, mission: Mission, seed: int = 0) -> None:
        self.mission = mission
        self.seed = seed  # unused: the ideal network is not random
        self._model = AwareNetwork(mission)

    def exchange(
        self,
        step: int,
        uav_locations: Mapping[str, Point],
        up: frozenset[str],
        holdings: Holdings,
    ) -> Exchange:
        groups = self._model.contact_groups(uav_locations, up)
        links = linked_pairs(self.mission, uav_locations, up)
        return Exchange(links=links, groups=groups, holdings=share(holdings, groups))
