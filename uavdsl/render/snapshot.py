"""The state of the world at one step, as the map draws it: from a plan or from a trace.

A :class:`Snapshot` is plain data. From a plan it is the world model's state
(:func:`uavdsl.world.metrics.evaluate` in the real, ``aware`` network: plans
are executed in the real world whatever their model, docs/world-model.md) as
the plan expects it: the planner knows no events, so nothing is down. From a
trace it is the simulator's ground truth at that step, failures included.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.model import Mission, Point
from uavdsl.plan import Plan
from uavdsl.render.codes import STEP_OUT_OF_RANGE
from uavdsl.render.trace import Trace
from uavdsl.world.contact import linked_pairs
from uavdsl.world.metrics import evaluate

__all__ = ["Snapshot", "snapshot_from_plan", "snapshot_from_trace"]


@dataclass(frozen=True)
class Snapshot:
    """Where the UAVs are at ``step``, which radio nodes are down, the links up, who holds what.

    ``down`` includes UAVs whose radio is down. ``links`` are pairs of radio
    node names. ``holders`` lists, for each node holding pictures, the sorted
    targets it holds. ``source`` is ``"plan"`` or ``"trace"``.
    """

    step: int
    source: str
    uavs: Mapping[str, Point]
    status: Mapping[str, str]
    down: frozenset[str]
    links: tuple[tuple[str, str], ...]
    holders: Mapping[str, tuple[str, ...]]
    base_pictures: tuple[str, ...]


def _out_of_range(file: str, message: str) -> MissionError:
    return MissionError([Diagnostic(STEP_OUT_OF_RANGE, message, Span.point(file))])


def snapshot_from_plan(
    mission: Mission, plan: Plan, step: int, *, file: str = "<plan>"
) -> Snapshot:
    """The world model's state at ``step`` when the plan is executed in the real network.

    Any step up to the mission's horizon may be drawn: after its end a plan
    leaves its UAVs where they are. Raises ``E905`` outside ``0..horizon``.
    """
    last = max(mission.horizon, plan.steps)
    if not 0 <= step <= last:
        raise _out_of_range(file, f"step {step} is outside the plan's steps 0..{last}")
    state = evaluate(mission, plan.paths, "aware", until=step, stop_at_goal=False).state(step)
    return Snapshot(
        step=step,
        source="plan",
        uavs=dict(state.locations),
        status={u: "active" for u in mission.uavs},
        down=frozenset(),
        links=tuple(linked_pairs(mission, state.locations)),
        holders={n: tuple(sorted(ts)) for n, ts in state.holdings.items() if ts},
        base_pictures=tuple(sorted(state.base_pictures)),
    )


def snapshot_from_trace(trace: Trace, step: int) -> Snapshot:
    """The simulator's ground truth at ``step``; raises ``E905`` for a step the trace lacks."""
    if not 0 <= step < len(trace.steps):
        raise _out_of_range(
            trace.file,
            f"step {step} is not in the trace, which has steps 0..{len(trace.steps) - 1}",
        )
    record = trace.step(step)
    uavs = record["uavs"]
    down = set(record["down"]) | {u for u, e in uavs.items() if not e["radio"]}
    return Snapshot(
        step=step,
        source="trace",
        uavs={u: (e["at"][0], e["at"][1]) for u, e in uavs.items()},
        status={u: e["status"] for u, e in uavs.items()},
        down=frozenset(down),
        links=tuple((a, b) for a, b in record["links"]),
        holders={n: tuple(ts) for n, ts in record["holders"].items() if ts},
        base_pictures=tuple(record["base_pictures"]),
    )
