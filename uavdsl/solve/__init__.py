"""Stage 4: the centralized mission planner on clingo (multi-shot, lexicographic).

:func:`plan_mission` returns a :class:`PlanResult` (a :class:`uavdsl.plan.Plan`
and solver statistics) or raises :class:`NoPlan`.
"""

from uavdsl.solve.planner import NoPlan, PlanResult, Progress, SolveStats, plan_mission

__all__ = ["NoPlan", "PlanResult", "Progress", "SolveStats", "plan_mission"]
