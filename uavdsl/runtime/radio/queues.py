"""What a node has to send over a link, and the queue discipline that orders it.

A node's queue holds two kinds of entries for each of its links:

- picture messages: the messages of a picture the node holds (wholly or in
  part) that the node at the other end lacks (pictures are shared with every
  node in contact, as in the ideal network, so every link is offered them);
- background batches: queued messages of a flow whose next hop is that link.

A :class:`Discipline` gives the order in which one link serves its entries.
:class:`MissionPriority` is the mission-aware layer of docs/network.md;
:class:`Fifo` serves in arrival order. A new discipline is one class with a
``key`` method.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Protocol

__all__ = [
    "Arrival",
    "PictureEntry",
    "BackgroundBatch",
    "Discipline",
    "MissionPriority",
    "Fifo",
    "discipline",
]

Arrival = tuple[int, int]
"""When something reached a node: (step, round within the step; -1 before the first round)."""


@dataclass(frozen=True)
class PictureEntry:
    """Messages of picture ``target`` that the sender can offer the receiver."""

    target: str
    index: int
    """The target's position in the mission (a fixed tie-break)."""
    arrival: Arrival
    """When the sender got the first message of the picture (or took it)."""
    taken: int
    """The first step at which any UAV held the picture."""
    at_base: bool
    """Whether the base held the picture when the step began."""


@dataclass
class BackgroundBatch:
    """``count`` queued messages of flow ``flow`` that reached this node at ``arrival``."""

    flow: int
    destination: str
    arrival: Arrival
    count: int
    ready: int
    """The first step at which the batch may be sent (a lost message waits for the next step)."""


class Discipline(Protocol):
    """Orders the entries a link serves; the smallest key is sent first."""

    name: ClassVar[str]

    def key(self, entry: PictureEntry | BackgroundBatch) -> tuple: ...


class MissionPriority:
    """Pictures before background; pictures the base lacks first, then the oldest taken first."""

    name: ClassVar[str] = "mission"

    def key(self, entry: PictureEntry | BackgroundBatch) -> tuple:
        if isinstance(entry, PictureEntry):
            return (0, entry.at_base, entry.taken, entry.index)
        return (1, entry.arrival, entry.flow)


class Fifo:
    """Arrival order at the sending node, pictures and background alike."""

    name: ClassVar[str] = "fifo"

    def key(self, entry: PictureEntry | BackgroundBatch) -> tuple:
        if isinstance(entry, PictureEntry):
            return (entry.arrival, 0, entry.index)
        return (entry.arrival, 1, entry.flow)


_DISCIPLINES: dict[str, type] = {"mission": MissionPriority, "fifo": Fifo}


def discipline(name: str) -> Discipline:
    """The discipline of ``network priority NAME``."""
    return _DISCIPLINES[name]()
