"""A valid plan and trace of the small mission, and the commands that read them."""

from __future__ import annotations

import json
from pathlib import Path

from tests.security.conftest import run


def plan_document(mission: Path) -> dict:
    """The planner's document for ``mission`` (a plain dict, ready to be mangled)."""
    return json.loads(run("plan", mission, "--format", "json", codes=(0,)).stdout)


def trace_lines(mission: Path, tmp: Path) -> list[str]:
    """The JSON Lines of a simulation trace of ``mission``."""
    out = tmp / "run.jsonl"
    run("simulate", mission, "--trace", out, codes=(0,))
    return out.read_text(encoding="utf-8").splitlines()


def plan_readers(mission: Path, plan: Path, tmp: Path) -> list[list[str | Path]]:
    """Every command line that reads ``plan`` as a plan document."""
    return [
        ["check", mission, plan],
        ["simulate", mission, "--plan", plan],
        ["render", mission, "--plan", plan, "-o", tmp / "out.svg"],
    ]


def trace_readers(mission: Path, trace: Path, tmp: Path) -> list[list[str | Path]]:
    """Every command line that reads ``trace`` as a simulation trace."""
    return [["render", mission, "--trace", trace, "-o", tmp / "replay.html"]]
