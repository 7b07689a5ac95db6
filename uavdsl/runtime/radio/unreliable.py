"""The unreliable network (docs/network.md): lossy, limited links and competing traffic.

:class:`UnreliableNetwork` moves messages over the links of each step:

- a picture is ``picture size`` messages; a node holds the picture once it has
  received all of them (from any senders, over any number of steps), and it
  forwards the messages it has as soon as it has them (store-and-forward per
  message). Pictures are offered to every node in contact, as the ideal
  network shares them with every node of a contact group;
- each direction of each link carries at most ``network bandwidth`` messages
  per step; a message is lost with the link's loss probability
  (:func:`~uavdsl.runtime.radio.channel.loss_probability`); a lost message used
  the capacity, stays with its sender and is sent again at a later step (the
  sender learns of the loss at the end of the step, so not over the same link
  in the same step);
- within a step, messages travel in rounds: in each round every node sends
  what it had at the start of the round, over each of its links, in the order
  of the queue discipline, while capacity lasts; what arrives in a round is
  forwarded from the next round on. Rounds stop when one delivers nothing new,
  so with loss 0% and unlimited bandwidth a step floods every contact group
  whole: the ideal network's holdings, exactly;
- background flows (:mod:`~uavdsl.runtime.radio.flows`) queue their messages
  at their source and compete for the same capacity.

Randomness: one ``random.Random(seed)`` per run, drawn only for a message sent
over a link whose loss probability is strictly between 0 and 1, one draw per
message, in this order: steps in order; within a step, rounds in order; within
a round, senders in the mission's radio-node order (the base, the relays, the
UAVs, as declared); for each sender, its links in that order of the receiver;
on each link, messages in the discipline's order (a picture's messages by
index). A message is lost when its draw is below the loss probability.
"""

from __future__ import annotations

import random
from collections.abc import Mapping
from typing import Any

from uavdsl.model import Mission, Point
from uavdsl.runtime.radio.channel import Channel, Radio
from uavdsl.runtime.radio.flows import Routes
from uavdsl.runtime.radio.queues import BackgroundBatch, PictureEntry, discipline
from uavdsl.runtime.radio.trace import (
    KindCounters,
    LinkLoad,
    NetworkStep,
    NetworkSummary,
    summarize,
)
from uavdsl.world.contact import AwareNetwork
from uavdsl.world.pictures import Holdings

__all__ = ["UnreliableNetwork", "settings_dict"]


def settings_dict(mission: Mission) -> dict[str, Any]:
    """The network settings as reported (``docs/network.md``)."""
    net = mission.network
    return {
        "bandwidth": net.bandwidth,
        "loss": [net.loss_near, net.loss_far],
        "picture_size": net.picture_size,
        "priority": net.priority,
        "flows": len(net.flows),
    }


class UnreliableNetwork:
    """The unreliable network (docs/network.md): the same mission, seed and steps, same results."""

    def __init__(self, mission: Mission, seed: int = 0) -> None:
        self.mission = mission
        self.seed = seed
        self.rng = random.Random(seed)
        net = mission.network
        self.size = net.picture_size
        self.full = (1 << self.size) - 1
        self.discipline = discipline(net.priority)
        self._contact = AwareNetwork(mission)
        self._radio = Radio(mission)
        self._order = {n: i for i, n in enumerate(mission.radio_nodes)}
        self._index = {t: i for i, t in enumerate(mission.targets)}
        self._masks: dict[str, dict[str, int]] = {n: {} for n in mission.radio_nodes}
        """The messages of each picture each node has, as a bit mask."""
        self._arrival: dict[str, dict[str, tuple[int, int]]] = {n: {} for n in mission.radio_nodes}
        self._taken: dict[str, int] = {}
        self._queues: dict[str, list[BackgroundBatch]] = {n: [] for n in mission.radio_nodes}
        self.steps: list[NetworkStep] = []

    def summary(self) -> NetworkSummary:
        """The counters of the run so far."""
        return summarize(settings_dict(self.mission), self.steps)

    # -- one step ---------------------------------------------------------------

    def exchange(
        self,
        step: int,
        uav_locations: Mapping[str, Point],
        up: frozenset[str],
        holdings: Holdings,
    ):
        from uavdsl.runtime.network import Exchange  # the protocol's module imports this one

        mission = self.mission
        full, masks, arrival = self.full, self._masks, self._arrival
        offered_pictures = 0
        for n, ts in holdings.items():
            mine = masks[n]
            for t in ts:
                if mine.get(t) != full:
                    mine[t] = full
                    arrival[n].setdefault(t, (step, -1))
                if t not in self._taken:
                    self._taken[t] = step
                    offered_pictures += self.size
        channel = self._radio.channel(uav_locations, up)
        groups = self._contact.contact_groups(uav_locations, up)
        routes = Routes(channel.neighbours)
        base = mission.base
        at_base = {t for t, m in masks[base].items() if m == full}
        background = self._generate(step, routes)
        pictures = KindCounters(offered=offered_pictures)
        completed, pictures, background, loads = self._rounds(
            step, channel, routes, at_base, pictures, background
        )
        result = dict(holdings)
        for n, ts in completed.items():
            result[n] = result[n] | frozenset(ts)
        self.steps.append(
            NetworkStep(
                step=step,
                loads=loads,
                queues=self._queue_lengths(channel),
                pictures=pictures,
                background=background,
            )
        )
        return Exchange(links=channel.pairs, groups=groups, holdings=result, trace=self.steps[-1])

    def _generate(self, step: int, routes: Routes) -> KindCounters:
        """Queue this step's background messages at their sources (or drop them)."""
        offered = dropped = 0
        for i, flow in enumerate(self.mission.network.flows):
            if not flow.active(step):
                continue
            if flow.source in routes.neighbours and routes.connected(flow.source, flow.destination):
                offered += flow.rate
                self._queues[flow.source].append(
                    BackgroundBatch(i, flow.destination, (step, -1), flow.rate, step)
                )
            else:
                dropped += flow.rate
        return KindCounters(offered=offered, dropped=dropped)

    def _rounds(
        self,
        step: int,
        channel: Channel,
        routes: Routes,
        at_base: set[str],
        pictures: KindCounters,
        background: KindCounters,
    ) -> tuple[dict[str, set[str]], KindCounters, KindCounters, tuple[LinkLoad, ...]]:
        masks, arrival, queues = self._masks, self._arrival, self._queues
        full, base, rng = self.full, self.mission.base, self.rng
        key = self.discipline.key
        index, taken = self._index, self._taken
        cap, loss, neighbours = channel.capacity, channel.loss, channel.neighbours
        next_hop = routes.next_hop
        failed: dict[tuple[str, str, str], int] = {}
        load: dict[tuple[str, str], list[int]] = {}
        completed: dict[str, set[str]] = {}
        p_sent = p_lost = p_delivered = 0
        b_sent = b_lost = b_delivered = 0
        active = [n for n in self.mission.radio_nodes if n in neighbours]
        round_ = 0
        while active:
            now = (step, round_)
            snapshot = {a: dict(masks[a]) for a in active}
            received: set[str] = set()
            for a in active:
                mine = snapshot[a]
                by_hop: dict[str, list[BackgroundBatch]] = {}
                for q in queues[a]:
                    if q.count and q.ready <= step and q.arrival < now:
                        hop = next_hop(a, q.destination)
                        if hop is not None:
                            by_hop.setdefault(hop, []).append(q)
                for b in neighbours[a]:
                    c = cap[(a, b)]
                    if c <= 0:
                        continue
                    theirs = masks[b]
                    entries: list[tuple[tuple, Any, int]] = []
                    for t, m in mine.items():
                        want = m & ~theirs.get(t, 0) & ~failed.get((a, b, t), 0)
                        if want:
                            e = PictureEntry(
                                t, index[t], arrival[a][t], taken.get(t, step), t in at_base
                            )
                            entries.append((key(e), e, want))
                    for q in by_hop.get(b, ()):
                        if q.count:
                            entries.append((key(q), q, 0))
                    if not entries:
                        continue
                    entries.sort(key=lambda x: x[0])
                    p = loss[(a, b)]
                    draw = 0.0 < p < 1.0
                    sent = lost = 0
                    for _, e, want in entries:
                        if c <= 0:
                            break
                        if isinstance(e, PictureEntry):
                            t = e.target
                            while want and c > 0:
                                bit = want & -want
                                want ^= bit
                                c -= 1
                                sent += 1
                                p_sent += 1
                                if p >= 1.0 or (draw and rng.random() < p):
                                    lost += 1
                                    p_lost += 1
                                    failed[(a, b, t)] = failed.get((a, b, t), 0) | bit
                                    continue
                                had = theirs.get(t, 0)
                                theirs[t] = had | bit
                                if not had:
                                    arrival[b].setdefault(t, now)
                                received.add(b)
                                if b == base:
                                    p_delivered += 1
                                if theirs[t] == full:
                                    completed.setdefault(b, set()).add(t)
                        else:
                            n = min(e.count, c)
                            c -= n
                            e.count -= n
                            if p >= 1.0:
                                ok = 0
                            elif draw:
                                ok = sum(1 for _ in range(n) if rng.random() >= p)
                            else:
                                ok = n
                            b_sent += n
                            b_lost += n - ok
                            sent += n
                            lost += n - ok
                            if n - ok:
                                queues[a].append(
                                    BackgroundBatch(
                                        e.flow, e.destination, e.arrival, n - ok, step + 1
                                    )
                                )
                            if ok:
                                if b == e.destination:
                                    b_delivered += ok
                                else:
                                    queues[b].append(
                                        BackgroundBatch(e.flow, e.destination, now, ok, step)
                                    )
                                    received.add(b)
                    cap[(a, b)] = c
                    if sent:
                        acc = load.setdefault((a, b), [0, 0])
                        acc[0] += sent
                        acc[1] += lost
            for a in active:
                queues[a] = [q for q in queues[a] if q.count]
            active = [n for n in self.mission.radio_nodes if n in received]
            round_ += 1
        order = self._order
        loads = tuple(
            LinkLoad(a, b, sent, lost)
            for (a, b), (sent, lost) in sorted(
                load.items(), key=lambda kv: (order[kv[0][0]], order[kv[0][1]])
            )
        )
        pictures = KindCounters(pictures.offered, p_sent, p_lost, p_delivered)
        background = KindCounters(
            background.offered, b_sent, b_lost, b_delivered, background.dropped
        )
        return completed, pictures, background, loads

    def _queue_lengths(self, channel: Channel) -> dict[str, int]:
        """Messages waiting at each node at the end of the step (non-empty queues only)."""
        masks = self._masks
        lengths: dict[str, int] = {}
        for n in self.mission.radio_nodes:
            waiting = sum(q.count for q in self._queues[n])
            mine = masks[n]
            for b in channel.neighbours.get(n, ()):
                theirs = masks[b]
                for t, m in mine.items():
                    waiting += (m & ~theirs.get(t, 0)).bit_count()
            if waiting:
                lengths[n] = waiting
        return lengths
