"""Shared fixtures: bundled missions, planned once per test session; the benches as modules."""

from __future__ import annotations

import importlib.util
import sys
from functools import cache
from pathlib import Path
from types import ModuleType

from uavdsl.checks.files import load_checked
from uavdsl.model import Mission
from uavdsl.plan import Plan
from uavdsl.solve.planner import plan_mission

ROOT = Path(__file__).resolve().parents[2]
MISSIONS = ROOT / "missions"


@cache
def bundled(name: str) -> tuple[Mission, Plan]:
    """A bundled mission and its aware mission plan."""
    mission = load_checked(MISSIONS / f"{name}.mission")
    return mission, plan_mission(mission, "aware").plan


def bench_module(name: str) -> ModuleType:
    """Import ``bench/NAME.py`` as the bench runs it, leaving ``sys.path`` as it was."""
    saved = list(sys.path)
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        spec = importlib.util.spec_from_file_location(name, ROOT / "bench" / f"{name}.py")
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module  # dataclasses look their module up there
        spec.loader.exec_module(module)
        return module
    finally:
        sys.path[:] = saved
