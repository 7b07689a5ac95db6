"""The simulator's ground truth: the real world (docs/world-model.md) with its events.

:class:`GroundTruth` holds the only copy of the real state. Each step it

1. executes the action of every UAV that still follows its own controller
   (a move to a non-neighbour, or over a blocked pair, is refused: the UAV
   stays, and its next observation shows it), moves diverted UAVs one hop
   along their shortest route and keeps stopped UAVs where they are;
2. applies the events of the new step (their effect holds from that step on);
3. lets every UAV with a working camera take the pictures at its location;
4. hands the radio traffic of the step to the :class:`SimulatedNetwork`
   (the ideal network of docs/world-model.md by default);
5. records the metrics with :class:`uavdsl.world.metrics.MetricsRecorder`.

Event semantics (``docs/agents.md``, "The world and its events", states them for users):
``fail``/``repair`` take radio nodes down/up; ``abort U`` at step N: U is where
its move of step N-1 took it and stays from then on, radio up; ``lose U``: U
stays, its radio goes down and it takes no more pictures (its wreck stays
visible to sensing); ``divert U to P``: from step N on U flies a shortest path
to P over the usable neighbour graph (recomputed every step), then stays;
``block``/``unblock`` make a neighbour pair unusable/usable for moves made at
that step and after. A ``divert`` after an ``abort`` sets the UAV flying again;
nothing revives a lost UAV.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property

from uavdsl.model import Event, Mission, Point, squared_distance
from uavdsl.runtime.network import IdealNetwork, SimulatedNetwork
from uavdsl.runtime.observation import Observation
from uavdsl.runtime.radio.trace import NetworkStep
from uavdsl.runtime.routes import next_hop, ordered_pair
from uavdsl.world.contact import group_index
from uavdsl.world.metrics import MetricsRecorder
from uavdsl.world.pictures import no_pictures, take_pictures, target_sites

__all__ = ["UAV_STATUSES", "UavState", "WorldState", "GroundTruth", "observe", "sensed_locations"]

UAV_STATUSES = ("active", "aborted", "lost", "diverted")
"""The ground truth's statuses; the simulation adds ``done`` for an agent whose goal is achieved."""


@dataclass(frozen=True)
class UavState:
    """One UAV in the real world at one step."""

    at: Point
    status: str
    radio: bool
    pictures: frozenset[str]


@dataclass(frozen=True)
class WorldState:
    """The real world at the end of one step: after events, pictures and radio traffic."""

    step: int
    uavs: Mapping[str, UavState]
    down: frozenset[str]
    """Radio nodes that are down (failed fixed nodes, failed or lost UAV radios)."""
    blocked: frozenset[tuple[Point, Point]]
    links: tuple[tuple[str, str], ...]
    groups: tuple[frozenset[str], ...]
    holdings: Mapping[str, frozenset[str]]
    events: tuple[Event, ...]
    """The events that took effect at this step."""
    refused: tuple[str, ...]
    """UAVs whose move into this step was refused (not a usable neighbour pair)."""
    base: str
    network: NetworkStep | None = None
    """What the unreliable network did at this step (``None`` on the ideal network)."""

    @property
    def base_pictures(self) -> frozenset[str]:
        return self.holdings[self.base]

    @cached_property
    def group_of(self) -> dict[str, frozenset[str]]:
        return group_index(self.groups)

    def locations(self) -> dict[str, Point]:
        return {u: s.at for u, s in self.uavs.items()}


def sensed_locations(mission: Mission, here: Point) -> tuple[Point, ...]:
    """The locations within sensing range of ``here`` (sorted), ``here`` included."""
    r2 = mission.sensing_range * mission.sensing_range
    return tuple(p for p in mission.locations if squared_distance(p, here) <= r2)


def observe(mission: Mission, state: WorldState, uav: str) -> Observation:
    """What ``uav`` observes in ``state`` (docs/agents.md), as values only.

    A UAV whose radio is down is in contact with nobody, so it learns nothing
    about the base's pictures.
    """
    me = state.uavs[uav]
    group = state.group_of[uav] if me.radio else frozenset((uav,))
    sensed = sensed_locations(mission, me.at)
    inside = set(sensed)
    seen = tuple((v, s.at) for v, s in sorted(state.uavs.items()) if v != uav and s.at in inside)
    return Observation(
        step=state.step,
        uav=uav,
        at=me.at,
        radio=me.radio,
        pictures=state.holdings[uav],
        in_contact=frozenset(group - {uav}),
        seen=seen,
        sensed=sensed,
        base_pictures=state.base_pictures if mission.base in group else None,
    )


class GroundTruth:
    """The real world, advanced one step at a time; see the module docstring."""

    def __init__(self, mission: Mission, network: SimulatedNetwork | None = None) -> None:
        self.mission = mission
        self.network = network if network is not None else IdealNetwork(mission)
        self.recorder = MetricsRecorder(mission)
        self._sites = target_sites(mission)
        self._events: dict[int, list[Event]] = {}
        for ev in mission.events:
            self._events.setdefault(ev.step, []).append(ev)
        self._divert_to: dict[str, Point] = {}
        starts = {u: mission.position[u] for u in mission.uavs}
        status = {u: "active" for u in mission.uavs}
        self._state = self._settle(
            0, starts, status, frozenset(), frozenset(), no_pictures(mission), ()
        )

    @property
    def state(self) -> WorldState:
        return self._state

    @property
    def step(self) -> int:
        return self._state.step

    def observe(self, uav: str) -> Observation:
        """The observation of ``uav`` at the current step."""
        return observe(self.mission, self._state, uav)

    def usable(self, a: Point, b: Point) -> bool:
        """Whether a UAV at ``a`` may be at ``b`` after this step's move (or stay)."""
        if a == b:
            return True
        return b in self.mission.neighbours[a] and ordered_pair(a, b) not in self._state.blocked

    def advance(self, intents: Mapping[str, Point]) -> WorldState:
        """Execute one step: ``intents[u]`` is where active UAV ``u`` wants to be next.

        A missing intent is a stay. Intents of UAVs that no longer follow their
        controller (aborted, lost, diverted) are ignored.
        """
        old = self._state
        nxt: dict[str, Point] = {}
        refused: list[str] = []
        for u, s in old.uavs.items():
            here = s.at
            if s.status == "active":
                want = intents.get(u, here)
                if self.usable(here, want):
                    nxt[u] = want
                else:
                    nxt[u] = here
                    refused.append(u)
            elif s.status == "diverted":
                place = self._divert_to[u]
                nxt[u] = next_hop(self.mission.neighbours, here, place.__eq__, old.blocked)
            else:
                nxt[u] = here
        status = {u: s.status for u, s in old.uavs.items()}
        self._state = self._settle(
            old.step + 1, nxt, status, old.down, old.blocked, old.holdings, tuple(refused)
        )
        return self._state

    def _settle(
        self,
        step: int,
        locations: dict[str, Point],
        status: dict[str, str],
        down: frozenset[str],
        blocked: frozenset[tuple[Point, Point]],
        holdings: Mapping[str, frozenset[str]],
        refused: tuple[str, ...],
    ) -> WorldState:
        """Apply the events of ``step``, take pictures, run the radio, record the metrics."""
        events = tuple(self._events.get(step, ()))
        down_set, blocked_set = set(down), set(blocked)
        for ev in events:
            if ev.kind == "fail":
                down_set.update(ev.subjects)
            elif ev.kind == "repair":
                down_set.difference_update(s for s in ev.subjects if status.get(s) != "lost")
            elif ev.kind in ("abort", "lose", "divert"):
                for u in ev.subjects:
                    if status[u] == "lost":
                        continue
                    if ev.kind == "abort":
                        status[u] = "aborted"
                    elif ev.kind == "lose":
                        status[u] = "lost"
                        down_set.add(u)
                    else:
                        assert ev.place is not None
                        status[u] = "diverted"
                        self._divert_to[u] = ev.place
            elif ev.kind == "block" and ev.pair is not None:
                blocked_set.add(ev.pair)
            elif ev.kind == "unblock" and ev.pair is not None:
                blocked_set.discard(ev.pair)
        mission = self.mission
        up = frozenset(n for n in mission.radio_nodes if n not in down_set)
        cameras = [u for u in mission.uavs if status[u] != "lost"]
        taken = take_pictures(holdings, locations, self._sites, cameras)
        exchange = self.network.exchange(step, locations, up, taken)
        self.recorder.record(step, exchange.holdings)
        uavs = {
            u: UavState(
                at=locations[u],
                status=status[u],
                radio=u in up,
                pictures=exchange.holdings[u],
            )
            for u in mission.uavs
        }
        return WorldState(
            step=step,
            uavs=uavs,
            down=frozenset(down_set),
            blocked=frozenset(blocked_set),
            links=exchange.links,
            groups=exchange.groups,
            holdings=dict(exchange.holdings),
            events=events,
            refused=refused,
            base=mission.base,
            network=exchange.trace,
        )
