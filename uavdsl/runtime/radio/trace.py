"""What the unreliable network did: per step (the trace) and per run (the counters).

Kept apart from the model, as ns-3 keeps its trace sources apart from its
devices: :class:`~uavdsl.runtime.radio.unreliable.UnreliableNetwork` fills a
:class:`NetworkStep` per step, the simulation stores them with its step
records, and :func:`summarize` adds them up for the report (docs/network.md:
messages offered, sent, lost and delivered, by kind, and the largest queue).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

__all__ = ["KindCounters", "LinkLoad", "NetworkStep", "NetworkSummary", "summarize"]


@dataclass(frozen=True)
class KindCounters:
    """Message counters for one kind of traffic (pictures or background).

    ``offered``: messages that entered the network (a picture's ``size``
    messages when it is first taken; a flow's ``rate`` per step while its ends
    are in contact); ``sent``: transmissions over a link, lost ones included;
    ``lost``: transmissions lost; ``delivered``: messages that reached their
    destination (the base, for pictures); ``dropped``: background messages not
    sent because the flow's ends were not in contact.
    """

    offered: int = 0
    sent: int = 0
    lost: int = 0
    delivered: int = 0
    dropped: int = 0

    def __add__(self, other: KindCounters) -> KindCounters:
        return KindCounters(
            self.offered + other.offered,
            self.sent + other.sent,
            self.lost + other.lost,
            self.delivered + other.delivered,
            self.dropped + other.dropped,
        )

    def to_dict(self) -> dict[str, int]:
        return {
            "offered": self.offered,
            "sent": self.sent,
            "lost": self.lost,
            "delivered": self.delivered,
            "dropped": self.dropped,
        }


@dataclass(frozen=True)
class LinkLoad:
    """One direction of one link at one step: messages sent over it and how many were lost."""

    sender: str
    receiver: str
    sent: int
    lost: int

    def to_list(self) -> list[Any]:
        return [self.sender, self.receiver, self.sent, self.lost]


@dataclass(frozen=True)
class NetworkStep:
    """The trace of one step: loads of the directions used, queues, counters.

    ``queues`` maps every node with a non-empty queue at the end of the step to
    its length in messages (background messages waiting there, plus the picture
    messages it holds that a node it is linked to lacks).
    """

    step: int
    loads: tuple[LinkLoad, ...] = ()
    queues: Mapping[str, int] = field(default_factory=dict)
    pictures: KindCounters = KindCounters()
    background: KindCounters = KindCounters()

    def to_dict(self) -> dict[str, Any]:
        """The ``network`` member of a trace step line (``docs/trace-format.md``)."""
        return {
            "loads": [x.to_list() for x in self.loads],
            "queues": dict(self.queues),
            "pictures": self.pictures.to_dict(),
            "background": self.background.to_dict(),
        }


@dataclass(frozen=True)
class NetworkSummary:
    """The counters of one run (docs/network.md) and the settings they were measured under."""

    settings: Mapping[str, Any]
    pictures: KindCounters
    background: KindCounters
    max_queue: int
    max_queue_node: str | None
    max_queue_step: int | None

    def to_dict(self) -> dict[str, Any]:
        return {
            "model": "unreliable",
            "settings": dict(self.settings),
            "pictures": self.pictures.to_dict(),
            "background": self.background.to_dict(),
            "max_queue": {
                "messages": self.max_queue,
                "node": self.max_queue_node,
                "step": self.max_queue_step,
            },
        }


def summarize(settings: Mapping[str, Any], steps: Iterable[NetworkStep]) -> NetworkSummary:
    """Add up the steps' counters; the largest queue is the first one seen of that length."""
    pictures, background = KindCounters(), KindCounters()
    best, node, at = 0, None, None
    for s in steps:
        pictures += s.pictures
        background += s.background
        for n, q in s.queues.items():
            if q > best:
                best, node, at = q, n, s.step
    return NetworkSummary(settings, pictures, background, best, node, at)
