"""Executing paths in a network model: the world state at each step, and the mission's metrics.

:func:`evaluate` is the plain-Python reading of docs/world-model.md that the ASP
encodings are tested against. At each step ``s`` it

1. places every UAV at ``path[s]`` (a path that ended leaves its UAV where it was),
2. lets every UAV at a target's location take a picture of it (step 0 included),
3. computes the contact groups of the chosen network model, and
4. gives every node every picture held in its group at step ``s``,

so a picture taken at ``s`` by a UAV in contact with the base reaches the base
at ``s`` (staleness 0). :class:`MetricsRecorder` turns the holdings of each step
into ``taken``, ``received`` and the mission length; the simulator reuses it.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from uavdsl.model import Mission, Point
from uavdsl.plan import Metrics, TargetMetrics
from uavdsl.world.contact import NetworkModel, network_model
from uavdsl.world.pictures import Holdings, no_pictures, share, take_pictures, target_sites

__all__ = [
    "StepState",
    "Evaluation",
    "MetricsRecorder",
    "advance",
    "location_at",
    "evaluate",
]


@dataclass(frozen=True)
class StepState:
    """The world at the end of one step, after pictures were taken and shared."""

    step: int
    locations: Mapping[str, Point]
    """Where each UAV is."""
    groups: tuple[frozenset[str], ...]
    """The contact groups (every radio node in exactly one)."""
    holdings: Mapping[str, frozenset[str]]
    """Which pictures each radio node holds."""
    base_pictures: frozenset[str]
    """The targets whose pictures the base has."""
    base_contacts: frozenset[str]
    """The other radio nodes in contact with the base."""


@dataclass(frozen=True)
class Evaluation:
    """The outcome of :func:`evaluate`: one state per step evaluated, and the metrics.

    ``states`` stop at the mission length when the evaluation stopped at the goal
    (nothing that the metrics depend on changes after it), else run to ``until``.
    """

    model: str
    until: int
    states: tuple[StepState, ...]
    metrics: Metrics

    def state(self, step: int) -> StepState:
        """The state at ``step``; raises ``IndexError`` for a step not evaluated."""
        if not 0 <= step < len(self.states):
            raise IndexError(f"step {step} was not evaluated (0..{len(self.states) - 1})")
        return self.states[step]


class MetricsRecorder:
    """Accumulates ``taken(t)``, ``received(t)`` and the mission length, one step at a time.

    ``taken(t)`` is the first step at which any UAV holds a picture of ``t``,
    ``received(t)`` the first at which the base does, the length the first step
    at which the base has pictures of all targets (docs/world-model.md).
    """

    def __init__(self, mission: Mission) -> None:
        self.mission = mission
        self.taken: dict[str, int] = {}
        self.received: dict[str, int] = {}
        self.length: int | None = None

    @property
    def done(self) -> bool:
        """True once the base has every picture: later steps change no metric."""
        return self.length is not None

    def record(self, step: int, holdings: Holdings) -> None:
        mission = self.mission
        held_by_uavs = frozenset().union(*(holdings[u] for u in mission.uavs))
        for t in held_by_uavs.difference(self.taken):
            self.taken[t] = step
        for t in holdings[mission.base].difference(self.received):
            self.received[t] = step
        if self.length is None and len(self.received) == len(mission.targets):
            self.length = step

    def metrics(self) -> Metrics:
        targets = {
            t: TargetMetrics(self.taken.get(t), self.received.get(t)) for t in self.mission.targets
        }
        return Metrics(targets=targets, length=self.length)


def location_at(path: Sequence[Point], step: int) -> Point:
    """Where a path is at ``step``; after its end the UAV stays at its last location."""
    return path[min(step, len(path) - 1)]


def advance(
    network: NetworkModel,
    holdings: Holdings,
    locations: Mapping[str, Point],
    sites: Mapping[Point, frozenset[str]],
    up: frozenset[str] | None = None,
    cameras: Iterable[str] | None = None,
) -> tuple[tuple[frozenset[str], ...], dict[str, frozenset[str]]]:
    """One step of the picture rules: take pictures, then share within the contact groups.

    Returns the contact groups and the new holdings.
    """
    groups = network.contact_groups(locations, up)
    return groups, share(take_pictures(holdings, locations, sites, cameras), groups)


def evaluate(
    mission: Mission,
    paths: Mapping[str, Sequence[Point]],
    model: str | NetworkModel = "aware",
    *,
    until: int | None = None,
    up: frozenset[str] | None = None,
    stop_at_goal: bool = True,
) -> Evaluation:
    """Execute ``paths`` under a network model and measure the mission (docs/world-model.md).

    ``paths[u][s]`` is where UAV ``u`` is at step ``s``; a UAV without a path stays
    at its start and a path that ends leaves its UAV there. Paths are taken as
    they are: whether they start right and move legally is
    :func:`uavdsl.world.check.check_plan`'s business. ``up`` is the set of radio
    nodes that work (``None``: all). The evaluation runs to ``until`` (default: the
    horizon), or stops at the mission length when ``stop_at_goal``.
    """
    network = model if isinstance(model, NetworkModel) else network_model(mission, model)
    last = mission.horizon if until is None else until
    if last < 0:
        raise ValueError(f"until must be a step (>= 0), got {last}")
    unknown = sorted(set(paths) - set(mission.uavs))
    if unknown:
        raise ValueError(f"paths for UAVs not in mission {mission.name}: {unknown}")
    empty = sorted(u for u, p in paths.items() if len(p) == 0)
    if empty:
        raise ValueError(f"empty paths for {empty}: a path has at least its start")
    start = {u: (mission.position[u],) for u in mission.uavs}
    full = {u: tuple(paths.get(u, start[u])) for u in mission.uavs}
    sites = target_sites(mission)
    holdings: Holdings = no_pictures(mission)
    recorder = MetricsRecorder(mission)
    states: list[StepState] = []
    for step in range(last + 1):
        locations = {u: location_at(full[u], step) for u in mission.uavs}
        groups, holdings = advance(network, holdings, locations, sites, up)
        recorder.record(step, holdings)
        base_group = next(g for g in groups if mission.base in g)
        states.append(
            StepState(
                step=step,
                locations=locations,
                groups=groups,
                holdings=holdings,
                base_pictures=holdings[mission.base],
                base_contacts=base_group - {mission.base},
            )
        )
        if stop_at_goal and recorder.done:
            break
    return Evaluation(
        model=network.name, until=last, states=tuple(states), metrics=recorder.metrics()
    )
