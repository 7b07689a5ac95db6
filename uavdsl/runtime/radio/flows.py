"""Background traffic: flows that compete with pictures for the links' capacity.

A flow active at a step puts ``rate`` messages into its source's queue when its
source and destination are in contact (connected by links); otherwise the
step's messages are dropped at the source (counted, never queued). Queued
messages travel hop by hop along a shortest path of links, recomputed every
step (the topology moves with the UAVs); among equally short next hops the
first in the mission's radio-node order is taken. A message whose destination
is out of reach waits in its queue.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping, Sequence

__all__ = ["Routes"]


class Routes:
    """Shortest-path next hops over one step's links, computed per destination on demand."""

    def __init__(self, neighbours: Mapping[str, Sequence[str]]) -> None:
        self.neighbours = neighbours
        self._dist: dict[str, dict[str, int]] = {}

    def distances(self, destination: str) -> dict[str, int]:
        """Hops from every node that can reach ``destination`` (breadth-first search)."""
        found = self._dist.get(destination)
        if found is None:
            found = {destination: 0}
            queue = deque((destination,))
            while queue:
                n = queue.popleft()
                d = found[n] + 1
                for m in self.neighbours.get(n, ()):
                    if m not in found:
                        found[m] = d
                        queue.append(m)
            self._dist[destination] = found
        return found

    def next_hop(self, node: str, destination: str) -> str | None:
        """The neighbour of ``node`` one hop closer to ``destination`` (``None``: out of reach)."""
        dist = self.distances(destination)
        here = dist.get(node)
        if here is None or here == 0:
            return None
        for m in self.neighbours.get(node, ()):
            if dist.get(m) == here - 1:
                return m
        return None  # pragma: no cover - a BFS distance always has a predecessor

    def connected(self, a: str, b: str) -> bool:
        return a == b or a in self.distances(b)
