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

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from uavdsl.model import Point

__all__ = ["PLAN_FORMAT", "TargetMetrics", "Metrics", "Plan", "PlanFormatError"]

PLAN_FORMAT = "uavdsl-plan/1"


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
