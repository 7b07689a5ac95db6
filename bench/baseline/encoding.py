"""Instance facts for the baseline encoding (baseline.lp): raw coordinates, no precomputation.

Two variants: ``neighbour`` (the baseline to beat: a UAV chooses its move
among its neighbours only) and ``naive`` (it chooses among every location and
the move is filtered afterwards, the first version of the baseline).
"""

from __future__ import annotations

from pathlib import Path

from uavdsl.compile import Program
from uavdsl.compile.terms import name_term, point_term
from uavdsl.model import Mission

__all__ = ["BASELINE", "VARIANTS", "compile_baseline"]

VARIANTS = ("neighbour", "naive")

BASELINE = Path(__file__).with_name("baseline.lp")


def compile_baseline(mission: Mission, variant: str = "neighbour") -> Program:
    """The mission as facts for ``baseline.lp`` (strategy aware), runnable by the same driver."""
    if variant not in VARIANTS:
        raise ValueError(f"unknown baseline variant {variant!r}")
    lines = [f"% baseline instance: mission {mission.name}", f"radio_range({mission.radio_range})."]
    lines.append(f"moves({variant}).")
    lines.append(f"base({name_term(mission.base)}).")
    lines += [f"relay({name_term(r)})." for r in mission.relays]
    lines += [f"target({name_term(t)})." for t in mission.targets]
    lines += [f"uav({name_term(u)})." for u in mission.uavs]
    for n in (mission.base, *mission.relays):
        lines.append(f"node_at({name_term(n)},{point_term(mission.position[n])}).")
    for t in mission.targets:
        lines.append(f"target_at({name_term(t)},{point_term(mission.position[t])}).")
    for u in mission.uavs:
        lines.append(f"start({name_term(u)},{point_term(mission.position[u])}).")
    lines += [f"location({point_term(p)})." for p in mission.locations]
    for p in mission.locations:
        lines += [f"neighbour({point_term(p)},{point_term(q)})." for q in mission.neighbours[p]]
    n = len(mission.objectives)
    lines += [f"objective({o},{n - i})." for i, o in enumerate(mission.objectives)]
    return Program(
        mission=mission.name,
        strategy="aware",
        objectives=tuple(mission.objectives),
        horizon=mission.horizon,
        facts="\n".join(lines) + "\n",
        modules=(BASELINE,),
        length_bound=None,
    )
