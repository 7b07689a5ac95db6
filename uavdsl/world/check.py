"""The independent plan checker: is a plan executable in its mission, and does it tell the truth?

:func:`check_plan` verifies a :class:`~uavdsl.plan.Plan` against a checked
:class:`~uavdsl.model.Mission` with the plain-Python world model only, never
with the planner's ASP encodings, so it can catch the planner's mistakes.

Structure (``P1xx``): every UAV of the mission has a path, each starts where the
mission says, visits locations only, moves between neighbours only (``link``
and ``nofly`` respected) and ends by the horizon. Semantics (``P2xx``, only for
a structurally sound plan, since metrics of an impossible plan mean nothing):
the plan's metrics are what its own strategy's model predicts, and the plan
reaches the goal in the real (``aware``) world, where plans are executed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from uavdsl.model import Mission, Point
from uavdsl.plan import Metrics, Plan
from uavdsl.world.contact import NETWORK_MODELS
from uavdsl.world.metrics import evaluate

__all__ = ["PROBLEM_NAMES", "PlanProblem", "PlanCheck", "check_plan", "structural_problems"]

PROBLEM_NAMES: dict[str, str] = {
    "P101": "wrong-start",
    "P102": "illegal-move",
    "P103": "unknown-uav",
    "P104": "missing-uav",
    "P105": "beyond-horizon",
    "P106": "not-a-location",
    "P107": "unknown-strategy",
    "P108": "wrong-mission",
    "P201": "metrics-mismatch",
    "P202": "goal-not-reached",
}
"""Stable problem codes and their names (``docs/world-model.md`` lists them)."""


@dataclass(frozen=True)
class PlanProblem:
    """One thing wrong with a plan; ``uav`` and ``step`` say where, when they apply."""

    code: str
    message: str
    uav: str | None = None
    step: int | None = None

    @property
    def name(self) -> str:
        return PROBLEM_NAMES[self.code]

    def to_dict(self) -> dict[str, Any]:
        return {
            "code": self.code,
            "name": self.name,
            "message": self.message,
            "uav": self.uav,
            "step": self.step,
        }


@dataclass(frozen=True)
class PlanCheck:
    """The verdict on a plan, with what the plan claims and what the world model computes.

    ``predicted`` are the metrics under the plan's own strategy (``None`` when the
    strategy is unknown), ``real`` those in the real (``aware``) world. Both are
    computed for every plan, even a broken one, on its paths as read: a UAV
    without a path stays at its start, unknown UAVs and steps past the horizon
    are ignored.
    """

    mission: str
    strategy: str
    problems: tuple[PlanProblem, ...]
    claimed: Metrics
    predicted: Metrics | None
    real: Metrics

    @property
    def valid(self) -> bool:
        return not self.problems

    def to_dict(self) -> dict[str, Any]:
        return {
            "mission": self.mission,
            "strategy": self.strategy,
            "valid": self.valid,
            "problems": [p.to_dict() for p in self.problems],
            "metrics": {
                "claimed": self.claimed.to_dict(),
                "predicted": None if self.predicted is None else self.predicted.to_dict(),
                "real": self.real.to_dict(),
            },
        }


def _where(mission: Mission, p: Point) -> str:
    """A location for a message: its label, with coordinates when the label is a name."""
    label = mission.place_label(p)
    return label if label.startswith("(") else f"{label} ({p[0]}, {p[1]})"


MAX_REPORTED_PER_UAV = 5
"""Problems of one code reported per UAV; the rest are counted in one closing problem."""


def _capped(problems: list[PlanProblem]) -> list[PlanProblem]:
    """At most :data:`MAX_REPORTED_PER_UAV` of each code, then one "and N more" problem.

    A plan of a thousand steps off the map should say so in a few lines, not a thousand.
    """
    kept: list[PlanProblem] = []
    extra: dict[str, int] = {}
    for p in problems:
        seen = sum(1 for k in kept if k.code == p.code)
        if seen < MAX_REPORTED_PER_UAV:
            kept.append(p)
        else:
            extra[p.code] = extra.get(p.code, 0) + 1
    for code, count in extra.items():
        uav = next(p.uav for p in problems if p.code == code)
        more = f"{count} more {PROBLEM_NAMES[code]} problem{'s' if count > 1 else ''}"
        kept.append(PlanProblem(code, f"... and {more} in {uav}'s path", uav))
    return kept


def _path_problems(mission: Mission, uav: str, path: Sequence[Point]) -> list[PlanProblem]:
    """The structural problems of one UAV's path (codes P101, P102, P105, P106)."""
    problems: list[PlanProblem] = []
    start = mission.position[uav]
    if path[0] != start:
        problems.append(
            PlanProblem(
                "P101",
                f"{uav} starts at {_where(mission, path[0])}, "
                f"but the mission starts it at {_where(mission, start)}",
                uav,
                0,
            )
        )
    known = set(mission.locations)
    for step, p in enumerate(path):
        if p not in known:
            problems.append(
                PlanProblem(
                    "P106", f"{uav} is at {p} at step {step}, which is not a location", uav, step
                )
            )
    neighbours = mission.neighbours
    for step in range(len(path) - 1):
        a, b = path[step], path[step + 1]
        if a != b and a in known and b in known and b not in neighbours[a]:
            reason = (
                "a nofly pair"
                if (min(a, b), max(a, b)) in mission.nofly
                else f"farther apart than the move range {mission.move_range}"
            )
            problems.append(
                PlanProblem(
                    "P102",
                    f"{uav} moves at step {step} from {_where(mission, a)} to "
                    f"{_where(mission, b)}, which are not neighbours ({reason})",
                    uav,
                    step,
                )
            )
    if len(path) - 1 > mission.horizon:
        problems.append(
            PlanProblem(
                "P105",
                f"{uav}'s path runs to step {len(path) - 1}, beyond the horizon {mission.horizon}",
                uav,
                mission.horizon + 1,
            )
        )
    return problems


def _mismatches(claimed: Metrics, predicted: Metrics) -> list[str]:
    """What differs between two metrics, one readable phrase each, in a stable order."""
    found = []
    if claimed.length != predicted.length:
        found.append(f"length {claimed.length} vs {predicted.length}")
    if claimed.staleness != predicted.staleness:
        found.append(f"staleness {claimed.staleness} vs {predicted.staleness}")
    for t in sorted(set(claimed.targets) | set(predicted.targets)):
        c, p = claimed.targets.get(t), predicted.targets.get(t)
        if c is None or p is None:
            found.append(f"target {t} {'missing from' if c is None else 'unknown to'} the plan")
            continue
        if c.taken != p.taken:
            found.append(f"{t} taken {c.taken} vs {p.taken}")
        if c.received != p.received:
            found.append(f"{t} received {c.received} vs {p.received}")
    return found


def structural_problems(mission: Mission, plan: Plan) -> list[PlanProblem]:
    """Why ``plan`` cannot be executed in ``mission`` at all (``P103``-``P106``); empty if it can.

    What ``simulate --plan`` and ``render --plan`` check before they run a plan:
    a teleporting or off-lattice plan is refused, as ``check`` reports it.
    """
    problems: list[PlanProblem] = []
    for uav in plan.paths:
        if uav not in mission.uavs:
            problems.append(PlanProblem("P103", f"the plan moves {uav}, not a UAV of the mission"))
    for uav in mission.uavs:
        path = plan.paths.get(uav)
        if not path:
            problems.append(PlanProblem("P104", f"the plan has no path for {uav}", uav))
        else:
            problems.extend(_capped(_path_problems(mission, uav, path)))
    return problems


def check_plan(mission: Mission, plan: Plan) -> PlanCheck:
    """Check ``plan`` against ``mission``; see the module docstring for what is checked."""
    problems: list[PlanProblem] = []
    if plan.mission != mission.name:
        problems.append(
            PlanProblem("P108", f"the plan is for mission {plan.mission!r}, not {mission.name!r}")
        )
    if plan.strategy not in NETWORK_MODELS:
        problems.append(
            PlanProblem(
                "P107",
                f"unknown strategy {plan.strategy!r}; expected one of {', '.join(NETWORK_MODELS)}",
            )
        )
    problems.extend(structural_problems(mission, plan))

    paths = {
        u: tuple(p[: mission.horizon + 1]) for u, p in plan.paths.items() if u in mission.uavs and p
    }
    real = evaluate(mission, paths, "aware").metrics
    predicted = (
        evaluate(mission, paths, plan.strategy).metrics if plan.strategy in NETWORK_MODELS else None
    )
    structural = any(p.code.startswith("P1") for p in problems)
    if not structural and predicted is not None:
        differences = _mismatches(plan.metrics, predicted)
        if differences:
            problems.append(
                PlanProblem(
                    "P201",
                    f"the plan's metrics differ from the {plan.strategy} model's "
                    f"(plan vs recomputed): {'; '.join(differences)}",
                )
            )
    if not structural and real.length is None:
        missing = ", ".join(t for t, m in real.targets.items() if m.received is None)
        problems.append(
            PlanProblem(
                "P202",
                f"executed in the real (aware) world the base still lacks pictures of "
                f"{missing} at the horizon {mission.horizon}: the mission fails",
            )
        )
    return PlanCheck(
        mission=mission.name,
        strategy=plan.strategy,
        problems=tuple(problems),
        claimed=plan.metrics,
        predicted=predicted,
        real=real,
    )
