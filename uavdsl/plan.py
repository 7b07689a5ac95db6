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

import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from uavdsl.diagnostics import Diagnostic, MissionError, Rule, Span
from uavdsl.limits import MAX_FILE_BYTES
from uavdsl.model import Point

__all__ = [
    "PLAN_FORMAT",
    "BAD_PLAN",
    "RULES",
    "TargetMetrics",
    "Metrics",
    "Plan",
    "PlanFormatError",
    "read_plan",
]

PLAN_FORMAT = "uavdsl-plan/1"

BAD_PLAN = "E901"

RULES: tuple[Rule, ...] = (
    Rule(
        BAD_PLAN,
        "bad-plan-document",
        "A --plan file is not a readable plan document (JSON or YAML, docs/plan-format.md).",
        bad="uavdsl simulate m.mission --plan notes.txt",
        good="uavdsl plan m.mission -o plan.json && uavdsl simulate m.mission --plan plan.json",
        explanation="Every command that takes `--plan` (`check`, `simulate`, `render`) reads "
        "it the same way: at most MAX_FILE_BYTES of UTF-8 text, JSON when it starts with "
        "`{` or `[`, YAML otherwise, in the format `uavdsl-plan/1`. The diagnostic points "
        "at the offending line of the plan file where the parser can tell.",
    ),
)
"""The plan document's diagnostic codes (collected by :mod:`uavdsl.checks.catalogue`)."""


class PlanFormatError(ValueError):
    """A plan document that does not follow ``docs/plan-format.md``."""


@dataclass(frozen=True)
class TargetMetrics:
    """``taken(t)`` and ``received(t)`` of spec section 3; ``None`` when it never happens."""

    taken: int | None
    received: int | None

    @property
    def staleness(self) -> int | None:
        if self.taken is None or self.received is None:
            return None
        return self.received - self.taken


@dataclass(frozen=True)
class Metrics:
    """Mission metrics of spec section 3. ``length`` is ``None`` for a failed mission."""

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
        try:
            targets = {
                str(t): TargetMetrics(_opt_int(m.get("taken")), _opt_int(m.get("received")))
                for t, m in dict(data.get("targets") or {}).items()
            }
            return cls(targets=targets, length=_opt_int(data.get("length")))
        except (AttributeError, TypeError, ValueError) as exc:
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
    """False when a wall-clock limit stopped the planner (spec section 11)."""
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
        """Read a plan document; raises :class:`PlanFormatError` with a readable reason."""
        if not isinstance(data, Mapping):
            raise PlanFormatError("a plan document is a mapping at the top level")
        if data.get("format") != PLAN_FORMAT:
            raise PlanFormatError(f"'format' must be {PLAN_FORMAT!r}, got {data.get('format')!r}")
        try:
            paths: dict[str, tuple[Point, ...]] = {}
            for uav, entry in dict(data["uavs"]).items():
                here = _point(entry["start"])
                path = [here]
                for i, act in enumerate(entry.get("actions") or []):
                    if int(act["step"]) != i:
                        raise PlanFormatError(f"uav {uav}: action {i} has step {act['step']}")
                    if act["action"] == "move":
                        here = _point(act["to"])
                    elif act["action"] != "stay":
                        raise PlanFormatError(f"uav {uav}: unknown action {act['action']!r}")
                    path.append(here)
                paths[str(uav)] = tuple(path)
            return cls(
                mission=str(data["mission"]),
                strategy=str(data["strategy"]),
                optimal=bool(data["optimal"]),
                paths=paths,
                metrics=Metrics.from_dict(data.get("metrics") or {}),
                objectives=tuple(str(o) for o in data.get("objectives") or ("length", "staleness")),
                extra=dict(data.get("extra") or {}),
                proven=None
                if data.get("proven") is None
                else tuple(str(o) for o in data["proven"]),
                reproducible=data.get("reproducible", True) is not False,
            )
        except PlanFormatError:
            raise
        except KeyError as exc:
            raise PlanFormatError(f"missing field {exc}") from None
        except (TypeError, ValueError, AttributeError) as exc:
            raise PlanFormatError(f"malformed plan document: {type(exc).__name__}: {exc}") from None


def _point(value: Any) -> Point:
    if not isinstance(value, list | tuple) or len(value) != 2:
        raise PlanFormatError(f"a location is [x, y], got {value!r}")
    x, y = value
    if not all(type(v) is int for v in (x, y)):  # bool is an int subclass: refuse it
        raise PlanFormatError(f"a location is [x, y] with integers, got {value!r}")
    return (x, y)


def _opt_int(value: Any) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError(f"expected an integer or null, got {value!r}")
    return value


def read_plan(path: str | os.PathLike[str]) -> Plan:
    """Read a plan document file, JSON or YAML told apart by content.

    Raises :class:`~uavdsl.diagnostics.MissionError` with one ``E901``
    diagnostic located in the file (and the file's text in ``sources``) when it
    cannot be read, is larger than ``MAX_FILE_BYTES``, is not UTF-8, does not
    parse, or does not follow the format.
    """
    name = os.fspath(path)

    def fail(message: str, line: int = 1, column: int = 1, text: str | None = None):
        where = Span.point(name, line, column)
        return MissionError([Diagnostic(BAD_PLAN, message, where)], {name: text} if text else None)

    try:
        size = Path(name).stat().st_size
        if size > MAX_FILE_BYTES:
            raise fail(f"plan file too large ({size} bytes > {MAX_FILE_BYTES})")
        data = Path(name).read_bytes()
    except OSError as exc:
        raise fail(f"cannot read the plan: {exc.strerror or exc}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise fail("the plan is not UTF-8 text", line, column) from None
    try:
        is_json = text.lstrip().startswith(("{", "["))
        document = json.loads(text) if is_json else yaml.safe_load(text)
    except json.JSONDecodeError as exc:
        raise fail(f"not valid JSON: {exc.msg}", exc.lineno, exc.colno, text) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line, column = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        problem = getattr(exc, "problem", None) or exc
        raise fail(f"not valid YAML: {problem}", line, column, text) from None
    try:
        return Plan.from_dict(document)
    except PlanFormatError as exc:
        raise fail(f"not a plan document: {exc}", text=text) from None
