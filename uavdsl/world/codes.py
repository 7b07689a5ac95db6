"""The plan problems of ``uavdsl check`` (``P1xx`` structure, ``P2xx`` semantics), documented.

:mod:`uavdsl.world.check` reports them as :class:`~uavdsl.world.check.PlanProblem`
values (a plan document has no source lines to point at, so they are not
located diagnostics); this module describes each one the way the diagnostic
catalogue describes the mission codes, for ``docs/diagnostics.md``. ``bad`` and
``good`` describe a plan for the mission in :data:`EXAMPLE_MISSION`, one field
per line: ``u1: (0, 0) -> (3, 0)`` is u1's path (step 0 first; ``u1:`` alone: no
path), ``strategy: X``,
``mission: X`` and ``metrics: length N, staleness M`` the plan's fields; a
field not given is the good plan's.
"""

from __future__ import annotations

from uavdsl.diagnostics import Rule

__all__ = ["EXAMPLE_MISSION", "PLAN_RULES"]

EXAMPLE_MISSION = """\
mission m
radio range 3
move range 3
horizon 4
base hb at (0, 0)
target t1 at (6, 0)
waypoint w1 at (3, 0)
uav u1 at hb
"""
"""The mission the examples' plans are for: u1 flies hb -> w1 -> t1 and back into range."""

_GOOD = "u1: (0, 0) -> (3, 0) -> (6, 0) -> (3, 0)"

PLAN_RULES: tuple[Rule, ...] = (
    Rule(
        "P101",
        "wrong-start",
        "A UAV's path does not start at the UAV's start location.",
        bad="u1: (3, 0) -> (6, 0) -> (3, 0)",
        good=_GOOD,
    ),
    Rule(
        "P102",
        "illegal-move",
        "Two consecutive locations of a path are neither equal nor neighbours.",
        bad="u1: (0, 0) -> (6, 0) -> (3, 0)",
        good=_GOOD,
        explanation="Neighbours are the locations within the move range, plus the pairs of "
        "`link` statements, minus the pairs of `nofly` statements.",
    ),
    Rule(
        "P103",
        "unknown-uav",
        "The plan has a path for a name that is not a UAV of the mission.",
        bad=_GOOD + "\nu9: (0, 0)",
        good=_GOOD,
    ),
    Rule(
        "P104",
        "missing-uav",
        "A UAV of the mission has no path in the plan.",
        bad="u1:",
        good=_GOOD,
    ),
    Rule(
        "P105",
        "beyond-horizon",
        "A path has positions after the mission's horizon.",
        bad="u1: (0, 0) -> (3, 0) -> (6, 0) -> (3, 0) -> (0, 0) -> (0, 0)",
        good=_GOOD,
    ),
    Rule(
        "P106",
        "not-a-location",
        "A path visits coordinates that are not a location of the mission.",
        bad="u1: (0, 0) -> (3, 1) -> (6, 0) -> (3, 0)",
        good=_GOOD,
    ),
    Rule(
        "P107",
        "unknown-strategy",
        "The plan's strategy is not `aware`, `optimistic` or `unaware`.",
        bad="strategy: hopeful",
        good="strategy: aware",
    ),
    Rule(
        "P108",
        "wrong-mission",
        "The plan names another mission.",
        bad="mission: other",
        good="mission: m",
    ),
    Rule(
        "P201",
        "metrics-mismatch",
        "The plan's metrics differ from what its strategy's model computes for its paths.",
        bad="metrics: length 2, staleness 0",
        good="metrics: length 3, staleness 1",
        explanation="Checked only for a plan without `P1xx` problems: the metrics of a plan "
        "that cannot be flown mean nothing.",
    ),
    Rule(
        "P202",
        "goal-not-reached",
        "Executed in the real (`aware`) world, the base lacks some picture at the horizon.",
        bad="u1: (0, 0) -> (3, 0) -> (6, 0) -> (6, 0)",
        good=_GOOD,
        explanation="Whatever the plan's strategy, plans are executed in the real world, "
        "where a picture reaches the base only over radio links.",
    ),
)
"""Every plan problem code, in code order (``uavdsl.world.check.PROBLEM_NAMES``)."""
