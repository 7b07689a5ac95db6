"""Shared fixtures: bundled missions, planned once per test session."""

from __future__ import annotations

from functools import cache
from pathlib import Path

from uavdsl.checks.api import load_checked
from uavdsl.model import Mission
from uavdsl.plan import Plan
from uavdsl.solve.planner import plan_mission

MISSIONS = Path(__file__).resolve().parents[2] / "missions"


@cache
def bundled(name: str) -> tuple[Mission, Plan]:
    """A bundled mission and its aware mission plan."""
    mission = load_checked(MISSIONS / f"{name}.mission")
    return mission, plan_mission(mission, "aware").plan
