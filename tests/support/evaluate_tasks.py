"""Task functions for the evaluation engines' tests, importable by spawned worker processes."""

from __future__ import annotations

import os
from typing import Any

from uavdsl.evaluate.runs import RunSpec, run_task

CRASH_SEED = 13
"""A run with this seed kills the worker process that runs it."""


def crash_on_seed(spec: RunSpec) -> dict[str, Any]:
    """``run_task``, except that the run with :data:`CRASH_SEED` kills its worker."""
    if spec.seed == CRASH_SEED:
        os._exit(9)
    return run_task(spec)


REASONING_LIMIT = 60.0
"""Seconds per agent reasoning call: so generous that no wall-clock limit triggers even on a
loaded machine, so every row is reproducible and engines can be compared row for row."""
LIMITS = ["--reasoning-limit", str(REASONING_LIMIT)]


def always_crash(spec: RunSpec) -> dict[str, Any]:
    """A worker that cannot run anything."""
    os._exit(3)
