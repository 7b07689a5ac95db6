"""The plan document: what the planner returns, the checker verifies and the simulator runs.

A plan fixes the location of every UAV at every step ``0..steps``; the action
at step ``s`` takes a UAV from ``path[s]`` to ``path[s + 1]`` (a move, or a
stay when both are equal). The serialized form (JSON or YAML) is documented
in ``docs/plan-format.md``::

    format: uavdsl-plan/1
    mission: relay_failure
    strategy: aware
    optimal: true
    objectives: [length, staleness]
    steps: 14
    metrics:
      length: 14
      staleness: 9
      targets: {t1: {taken: 5, received: 7}, ...}
    uavs:
      u1:
        start: [0, 0]
        actions:
          - {step: 0, action: move, to: [3, 3]}
          - {step: 1, action: stay}
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from uavdsl import documents, limits
from uavdsl.diagnostics import Diagnostic, MissionError, Rule, Span
from uavdsl.model import Point

__all__ = [
    "PLAN_FORMAT",
    "OBJECTIVES",
    "BAD_PLAN",
    "RULES",
    "TargetMetrics",
    "Metrics",
    "Plan",
    "PlanFormatError",
    "read_plan",
]

PLAN_FORMAT = "uavdsl-plan/1"

OBJECTIVES = ("length", "staleness")
"""What a plan may optimise: the mission language's ``optimize`` vocabulary."""

BAD_PLAN = "E901"

RULES: tuple[Rule, ...] = (
    Rule(
        BAD_PLAN,
        "bad-plan-document",
        "A --plan file is not a readable plan document (JSON or YAML, docs/plan-format.md).",
        bad="uavdsl simulate m.mission --plan notes.txt",
        good="uavdsl plan m.mission -o plan.json && uavdsl simulate m.mission --plan plan.json",
        explanation="Every command that takes `--plan` (`check`, `simulate`, `render`) reads "
        "it the same way: a regular file (never a device or a FIFO) of at most "
        "`MAX_PLAN_BYTES` of UTF-8 text, JSON when it starts with `{` or `[`, YAML "
        "otherwise (no aliases), nested at most `MAX_DOCUMENT_DEPTH` deep, in the format "
        "`uavdsl-plan/1` read strictly: `optimal` is `true` or `false`, `objectives` a "
        "list of `length` and `staleness`, steps and coordinates integers within the "
        "documented limits. The diagnostic points at the offending line of the plan "
        "file where the parser can tell.",
    ),
)
"""The plan document's diagnostic codes (collected by :mod:`uavdsl.checks.catalogue`)."""


class PlanFormatError(ValueError):
    """A plan document that does not follow ``docs/plan-format.md``."""


@dataclass(frozen=True)
class TargetMetrics:
    """``taken(t)`` and ``received(t)`` of docs/world-model.md; ``None`` when it never happens."""

    taken: int | None
    received: int | None

    @property
    def staleness(self) -> int | None:
        if self.taken is None or self.received is None:
            return None
        return self.received - self.taken


@dataclass(frozen=True)
class Metrics:
    """Mission metrics (docs/world-model.md). ``length`` is ``None`` for a failed mission."""

    targets: Mapping[str, TargetMetrics]
    length: int | None

    @property
    def success(self) -> bool:
        return self.length is not None

    @property
    def staleness(self) -> int | None:
        """Total staleness; defined only when every picture reached the base."""
        values = [m.staleness for m in self.targets.values()]
        if any(v is None for v in values):
            return None
        return sum(values)  # type: ignore[arg-type]

    def to_dict(self) -> dict[str, Any]:
        return {
            "success": self.success,
            "length": self.length,
            "staleness": self.staleness,
            "targets": {
                t: {"taken": m.taken, "received": m.received, "staleness": m.staleness}
                for t, m in self.targets.items()
            },
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Metrics:
        """Read ``metrics`` of a plan document; raises :class:`PlanFormatError`."""
        d = documents
        steps = (0, limits.MAX_HORIZON)
        try:
            data = d.need_mapping(data, "metrics", 8)
            targets = {}
            entries = data.get("targets") or {}
            for t, m in d.need_mapping(entries, "metrics targets", limits.MAX_STATEMENTS).items():
                m = d.need_mapping(m, f"metrics of {t}", 8)
                targets[t] = TargetMetrics(
                    d.need_opt_int(m.get("taken"), f"{t} taken", *steps),
                    d.need_opt_int(m.get("received"), f"{t} received", *steps),
                )
            length = d.need_opt_int(data.get("length"), "metrics length", *steps)
            return cls(targets=targets, length=length)
        except d.DocumentError as exc:
            raise PlanFormatError(f"bad metrics: {exc}") from None


@dataclass(frozen=True)
class Plan:
    """Locations of every UAV at every step ``0..steps``, and what the planner predicted.

    ``metrics`` are the planner's prediction under its own network model
    (``strategy``); the checker recomputes them in the real world model.
    ``optimal`` is true only when the solver proved optimality.
    """

    mission: str
    strategy: str
    optimal: bool
    paths: Mapping[str, tuple[Point, ...]]
    metrics: Metrics
    objectives: tuple[str, ...] = ("length", "staleness")
    extra: Mapping[str, Any] = field(default_factory=dict, compare=False)
    proven: tuple[str, ...] | None = None
    """The objectives proven optimal (a prefix of ``objectives``; ``None``: not said)."""
    reproducible: bool = True
    """False when a wall-clock limit stopped the planner (docs/asp.md)."""
    """Free-form information (solver statistics, time spent) carried into the document."""

    @property
    def steps(self) -> int:
        return max((len(p) for p in self.paths.values()), default=1) - 1

    def location(self, uav: str, step: int) -> Point:
        """Where ``uav`` is at ``step``; after the plan's end it stays where it was."""
        path = self.paths[uav]
        return path[min(step, len(path) - 1)]

    def to_dict(self) -> dict[str, Any]:
        uavs: dict[str, Any] = {}
        for uav, path in self.paths.items():
            actions = []
            for s in range(len(path) - 1):
                if path[s + 1] == path[s]:
                    actions.append({"step": s, "action": "stay"})
                else:
                    actions.append({"step": s, "action": "move", "to": list(path[s + 1])})
            uavs[uav] = {"start": list(path[0]), "actions": actions}
        doc: dict[str, Any] = {
            "format": PLAN_FORMAT,
            "mission": self.mission,
            "strategy": self.strategy,
            "optimal": self.optimal,
            "objectives": list(self.objectives),
            **({} if self.proven is None else {"proven": list(self.proven)}),
            **({} if self.reproducible else {"reproducible": False}),
            "steps": self.steps,
            "metrics": self.metrics.to_dict(),
            "uavs": uavs,
        }
        if self.extra:
            doc["extra"] = dict(self.extra)
        return doc

    @classmethod
    def from_dict(cls, data: Any) -> Plan:
        """Read a plan document; raises :class:`PlanFormatError` with a readable reason.

        The reading is strict (``docs/plan-format.md``): ``optimal`` is a bool,
        ``objectives`` a list drawn from :data:`OBJECTIVES`, steps and coordinates
        are integers within the documented limits, and each action's ``step`` is
        its index.
        """
        try:
            return cls._read(data)
        except documents.DocumentError as exc:
            raise PlanFormatError(str(exc)) from None

    @classmethod
    def _read(cls, data: Any) -> Plan:
        d = documents
        if not isinstance(data, Mapping):
            raise PlanFormatError("a plan document is a mapping at the top level")
        if data.get("format") != PLAN_FORMAT:
            raise PlanFormatError(
                f"'format' must be {PLAN_FORMAT!r}, got {d.quoted(data.get('format'))}"
            )
        paths: dict[str, tuple[Point, ...]] = {}
        uavs = d.need_mapping(d.need(data, "uavs", "the plan"), "uavs", limits.MAX_UAVS)
        for uav, entry in uavs.items():
            d.need_str(uav, "a UAV name")
            paths[uav] = _path(uav, entry)
        objectives = d.need_list(
            data.get("objectives", list(OBJECTIVES)), "objectives", len(OBJECTIVES)
        )
        for o in objectives:
            if o not in OBJECTIVES:
                raise PlanFormatError(
                    f"objectives: {d.quoted(o)} is not one of {', '.join(OBJECTIVES)}"
                )
        if len(set(objectives)) != len(objectives):
            raise PlanFormatError("objectives: each objective is listed once")
        plan = cls(
            mission=d.need_str(d.need(data, "mission", "the plan"), "mission"),
            strategy=d.need_str(d.need(data, "strategy", "the plan"), "strategy"),
            optimal=d.need_bool(d.need(data, "optimal", "the plan"), "optimal"),
            paths=paths,
            metrics=Metrics.from_dict(data.get("metrics") or {}),
            objectives=tuple(objectives),
            extra=d.need_mapping(data.get("extra") or {}, "extra", 64),
            proven=_proven(data.get("proven"), objectives),
            reproducible=d.need_bool(data.get("reproducible", True), "reproducible"),
        )
        if "steps" in data:  # derived from the paths: only its type is checked
            d.need_int(data["steps"], "steps", 0, limits.MAX_HORIZON)
        return plan


def _proven(value: Any, objectives: Sequence[str]) -> tuple[str, ...] | None:
    """The objectives proven optimal: absent (not said), or a prefix of ``objectives``."""
    if value is None:
        return None
    proven = documents.need_list(value, "proven", len(OBJECTIVES))
    if list(proven) != list(objectives[: len(proven)]):
        raise PlanFormatError(
            f"proven: {', '.join(map(documents.quoted, proven)) or 'nothing'} is not a "
            f"prefix of the objectives {', '.join(objectives)}"
        )
    return tuple(proven)


def _path(uav: str, entry: Any) -> tuple[Point, ...]:
    """The locations of one UAV at steps ``0..``, from its ``start`` and ``actions``."""
    d = documents
    where = f"uav {uav}"
    entry = d.need_mapping(entry, where, 8)
    here = d.need_point(d.need(entry, "start", where), f"{where} start")
    path = [here]
    actions = d.need_list(entry.get("actions") or [], f"{where} actions", limits.MAX_HORIZON)
    for i, act in enumerate(actions):
        w = f"{where} action {i}"
        act = d.need_mapping(act, w, 8)
        if d.need_int(d.need(act, "step", w), f"{w} step", 0, limits.MAX_HORIZON) != i:
            raise PlanFormatError(f"{where}: action {i} has step {act['step']}")
        kind = d.need(act, "action", w)
        if kind == "move":
            here = d.need_point(d.need(act, "to", w), f"{w} to")
        elif kind != "stay":
            raise PlanFormatError(f"{w}: unknown action {d.quoted(kind)}")
        path.append(here)
    return tuple(path)


def read_plan(path: str | os.PathLike[str]) -> Plan:
    """Read a plan document file, JSON or YAML told apart by content.

    Raises :class:`~uavdsl.diagnostics.MissionError` with one ``E901``
    diagnostic located in the file (and the file's text in ``sources``) when it
    cannot be read (not a regular file, larger than ``MAX_PLAN_BYTES``, not
    UTF-8), does not parse, nests deeper than ``MAX_DOCUMENT_DEPTH``, or does
    not follow the format (:mod:`uavdsl.documents` reads it).
    """
    name = os.fspath(path)
    text: str | None = None
    try:
        text = documents.read_text(name, limits.MAX_PLAN_BYTES, "the plan")
        return Plan.from_dict(documents.parse_document(text))
    except documents.DocumentError as exc:
        where, message = Span.point(name, exc.line, exc.column), exc.message
    except PlanFormatError as exc:
        where, message = Span.point(name), f"not a plan document: {exc}"
    sources = {name: text} if text is not None else None
    raise MissionError([Diagnostic(BAD_PLAN, message, where)], sources)
