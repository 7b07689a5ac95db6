"""The unreliable network (docs/network.md), in the shape of ns-3: one object, one job.

- :mod:`~uavdsl.runtime.radio.channel` -- the links of one step: who hears whom,
  each link's length, loss probability and capacity per direction;
- :mod:`~uavdsl.runtime.radio.queues` -- what a node has to send and the queue
  discipline that orders it (``mission`` priority or ``fifo``; a new discipline
  is one class);
- :mod:`~uavdsl.runtime.radio.flows` -- background traffic: generation at the
  source, shortest-path next hops;
- :mod:`~uavdsl.runtime.radio.trace` -- what one step did (link loads, losses,
  queue lengths) and the counters of a run, kept apart from the model;
- :mod:`~uavdsl.runtime.radio.unreliable` -- :class:`UnreliableNetwork`, which
  wires them together behind :class:`uavdsl.runtime.network.SimulatedNetwork`.

``docs/network.md`` describes the model, its defaults and the order of random draws.
"""
