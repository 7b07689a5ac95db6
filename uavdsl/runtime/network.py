"""The simulated network: the one replaceable place where pictures travel over radio.

The ground truth (:mod:`uavdsl.runtime.truth`) takes the pictures and then asks
a :class:`SimulatedNetwork` to move them between radio nodes for one step. Two
layers satisfy the interface:

- :class:`IdealNetwork` (the default): the ideal network of docs/world-model.md,
  with the contact groups and picture sharing of :mod:`uavdsl.world` (every
  node gets every picture held in its contact group, at once);
- :class:`~uavdsl.runtime.radio.unreliable.UnreliableNetwork`: the unreliable
  network of docs/network.md (lossy, limited links, competing traffic), seeded
  by ``seed``; see :mod:`uavdsl.runtime.radio` and ``docs/network.md``.

:func:`network_for` chooses between them: any ``network``, ``picture`` or
``traffic`` statement selects the unreliable network, and the ``--network``
option of ``uavdsl simulate`` overrides the file.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

from uavdsl.model import Mission, Point
from uavdsl.world.contact import AwareNetwork, linked_pairs
from uavdsl.world.pictures import Holdings, share

if TYPE_CHECKING:
    from uavdsl.runtime.radio.trace import NetworkStep, NetworkSummary

__all__ = [
    "NETWORK_KINDS",
    "Exchange",
    "SimulatedNetwork",
    "IdealNetwork",
    "UnreliableNetwork",
    "network_for",
]

NETWORK_KINDS = ("ideal", "unreliable")
"""The simulated networks ``--network`` chooses from."""


@dataclass(frozen=True)
class Exchange:
    """The outcome of one step of radio: links up, contact groups, and the new holdings."""

    links: tuple[tuple[str, str], ...]
    groups: tuple[frozenset[str], ...]
    holdings: Mapping[str, frozenset[str]]
    trace: NetworkStep | None = None
    """What the unreliable network did at the step (``None`` for the ideal network)."""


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

    def summary(self) -> NetworkSummary | None:
        """The network's counters for the run so far (``None``: nothing to report)."""
        ...


class IdealNetwork:
    """The ideal network (docs/world-model.md): contact through chains of links, all shared."""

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

    def summary(self) -> None:
        """The ideal network has no counters: nothing is ever lost or queued."""
        return None


def network_for(mission: Mission, seed: int = 0, kind: str | None = None) -> SimulatedNetwork:
    """The simulated network of ``mission``: ``kind`` (``ideal`` | ``unreliable``) if given,
    else the unreliable network when the mission has any network statement."""
    if kind is None:
        kind = "unreliable" if mission.network.declared else "ideal"
    if kind not in NETWORK_KINDS:
        raise ValueError(f"unknown network {kind!r}; expected one of {', '.join(NETWORK_KINDS)}")
    if kind == "unreliable":
        return UnreliableNetwork(mission, seed)
    return IdealNetwork(mission, seed)


from uavdsl.runtime.radio.unreliable import UnreliableNetwork  # noqa: E402  (it imports Exchange)
