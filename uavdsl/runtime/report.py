"""The simulation report and the trace (``docs/trace-format.md``): plain data and their documents.

:class:`SimulationReport` is what :func:`uavdsl.runtime.simulation.simulate`
returns; :meth:`SimulationReport.to_dict` is the JSON/YAML report of
``uavdsl simulate`` and :func:`trace_lines` the JSON Lines trace. Both are
pure functions of the report, so the same run gives the same bytes.
"""

from __future__ import annotations

import json
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from uavdsl.model import Event, Mission, Point
from uavdsl.plan import Metrics
from uavdsl.runtime.agent import AgentReport, Decision
from uavdsl.runtime.radio.trace import NetworkStep, NetworkSummary

__all__ = ["TRACE_FORMAT", "UavRecord", "StepRecord", "SimulationReport", "trace_lines"]

TRACE_FORMAT = "uavdsl-trace/1"


@dataclass(frozen=True)
class UavRecord:
    """One UAV at one step as reported: ``status`` adds ``done`` and ``lost-link`` (its
    agent follows the lost-link behaviour) to the world's statuses."""

    at: Point
    status: str
    radio: bool
    pictures: frozenset[str]


@dataclass(frozen=True)
class StepRecord:
    """The real world at one step, and what the agents did at it."""

    step: int
    uavs: Mapping[str, UavRecord]
    down: frozenset[str]
    blocked: frozenset[tuple[Point, Point]]
    links: tuple[tuple[str, str], ...]
    contact: tuple[tuple[str, ...], ...]
    holdings: Mapping[str, frozenset[str]]
    base_pictures: frozenset[str]
    received: Mapping[str, int]
    events: tuple[Event, ...]
    refused: tuple[str, ...]
    agents: Mapping[str, Decision]
    network: NetworkStep | None = None
    """The unreliable network's trace of the step (``None`` on the ideal network)."""

    def to_dict(self) -> dict[str, Any]:
        """The step line of the trace (``docs/trace-format.md``)."""
        out = {
            "step": self.step,
            "uavs": {
                u: {
                    "at": list(s.at),
                    "status": s.status,
                    "radio": s.radio,
                    "pictures": sorted(s.pictures),
                }
                for u, s in self.uavs.items()
            },
            "down": sorted(self.down),
            "blocked": [[list(a), list(b)] for a, b in sorted(self.blocked)],
            "links": [list(p) for p in self.links],
            "contact": [list(g) for g in self.contact],
            "holders": {n: sorted(ts) for n, ts in self.holdings.items() if ts},
            "base_pictures": sorted(self.base_pictures),
            "received": dict(self.received),
            "events": [_event_dict(e) for e in self.events],
            "refused": list(self.refused),
            "agents": {u: _decision_dict(d) for u, d in self.agents.items() if d.noteworthy},
        }
        if self.network is not None:
            out["network"] = self.network.to_dict()
        return out


def _event_dict(ev: Event) -> dict[str, Any]:
    out: dict[str, Any] = {"kind": ev.kind, "subjects": list(ev.subjects)}
    if ev.place is not None:
        out["place"] = list(ev.place)
    if ev.pair is not None:
        out["pair"] = [list(ev.pair[0]), list(ev.pair[1])]
    return out


def _decision_dict(d: Decision) -> dict[str, Any]:
    out: dict[str, Any] = {}
    if d.unexpected:
        out["unexpected"] = list(d.unexpected)
    if d.explanation is not None:
        out["explanation"] = list(d.explanation)
    if d.replanned:
        out["replanned"] = True
        out["plan"] = [list(p) for p in d.plan or ()]
    if d.note:
        out["note"] = d.note
    if d.lost_link:
        out["lost_link"] = d.lost_link
    if d.heard:
        out["heard"] = [{"uav": u, "step": s} for u, s in d.heard]
    return out


@dataclass(frozen=True)
class SimulationReport:
    """The outcome of one simulation: plain data, never an exception for a failed mission.

    ``metrics`` are recomputed from the real world (docs/world-model.md); ``predicted``
    are the mission plan's. ``plan`` is every UAV's path in the mission plan.
    """

    mission: Mission
    strategy: str
    seed: int
    replan: bool
    plan: Mapping[str, tuple[Point, ...]]
    predicted: Metrics
    metrics: Metrics
    steps: tuple[StepRecord, ...]
    agents: Mapping[str, AgentReport]
    network: NetworkSummary | None = None
    """The unreliable network's counters (``None`` on the ideal network)."""
    share_plans: bool = False
    """The agents told their plans to the partners in radio contact (``share plans``)."""
    budget: int | None = None
    """The conflicts each reasoning call of the agents could use (``None``: no agent
    reasoned, the plan was executed blindly)."""

    @property
    def success(self) -> bool:
        return self.metrics.success

    @property
    def reproducible(self) -> bool:
        """No reasoning call was stopped by the wall-clock safety net (only by its budget)."""
        return all(a.reproducible for a in self.agents.values())

    def to_dict(self) -> dict[str, Any]:
        """The JSON/YAML report of ``uavdsl simulate`` (``docs/agents.md``)."""
        out = {
            "mission": self.mission.name,
            "strategy": self.strategy,
            "seed": self.seed,
            "replan": self.replan,
            "share_plans": self.share_plans,
            "budget": self.budget,
            "success": self.success,
            "reproducible": self.reproducible,
            "metrics": _metrics(self.metrics),
            "predicted": _metrics(self.predicted),
            "agents": {u: a.to_dict() for u, a in self.agents.items()},
            "steps": [s.to_dict() for s in self.steps],
        }
        if self.network is not None:
            out["network"] = self.network.to_dict()
        return out


def _metrics(m: Metrics) -> dict[str, Any]:
    d = m.to_dict()
    return {"length": d["length"], "staleness": d["staleness"], "targets": d["targets"]}


def _header(report: SimulationReport) -> dict[str, Any]:
    m = report.mission
    header: dict[str, Any] = {
        "format": TRACE_FORMAT,
        "mission": m.name,
        "strategy": report.strategy,
        "seed": report.seed,
        "replan": report.replan,
        "share_plans": report.share_plans,
        "budget": report.budget,
        "horizon": m.horizon,
        "radio_range": m.radio_range,
        "move_range": m.move_range,
        "sensing_range": m.sensing_range,
        "base": {"name": m.base, "at": list(m.position[m.base])},
        "relays": [{"name": r, "at": list(m.position[r])} for r in m.relays],
        "targets": [{"name": t, "at": list(m.position[t])} for t in m.targets],
        "locations": [list(p) for p in m.locations],
        "uavs": [{"name": u, "start": list(m.position[u])} for u in m.uavs],
        "plan": {u: [list(p) for p in path] for u, path in report.plan.items()},
    }
    if report.network is not None:
        header["network"] = dict(report.network.settings)
    return header


def trace_lines(report: SimulationReport) -> Iterator[str]:
    """The JSON Lines trace: header, one line per step, the summary; keys sorted."""
    yield _dumps(_header(report))
    for step in report.steps:
        yield _dumps(step.to_dict())
    summary = {
        "success": report.success,
        "reproducible": report.reproducible,
        **_metrics(report.metrics),
    }
    if report.network is not None:
        summary["network"] = report.network.to_dict()
    yield _dumps({"summary": summary})


def _dumps(obj: Any) -> str:
    return json.dumps(obj, sort_keys=True, separators=(", ", ": "), ensure_ascii=False)
