"""How long the planner may search: a deterministic budget, and one wall-clock deadline.

Reproducible reasoning (docs/asp.md, "Limits and the time limit"): every solver call
is bounded by a count, so that the answer never depends on the machine's speed or load.
:class:`Budget` is that count: clingo conflicts, shared by every solve call of
one planning run (the probe, the proof, the neighbourhood search, the
tie-break). :class:`Deadline` is the safety net: a wall-clock limit started
when the command starts, consulted by every phase (loading, compiling, the
greedy pre-plan, grounding, every solve). When the budget stops a search, the
plan is the same on every machine; when the deadline does, the plan is marked
not reproducible.
"""

from __future__ import annotations

import time
from collections.abc import Callable

__all__ = ["DEFAULT_BUDGET", "Budget", "Deadline"]

DEFAULT_BUDGET = 4_000_000
"""Conflicts one planning run may spend by default (measured: docs/performance.md).

Every bundled mission and every benchmark instance proven optimal within 60 s
needs far fewer (bench/results/planner.json: 3u/6t/144l 12k conflicts in all,
3u/4t/324l 4.6k, the paper mission 3.2k); a mission too hard to prove stops
here with its best plan, reproducibly (on this machine 4M conflicts are
minutes of search on the largest instances).
"""


class Budget:
    """A count of clingo conflicts, spent by the solve calls of one planning run.

    ``None`` is no limit. :meth:`take` gives the limit of one call (at most what
    is left), :meth:`spend` records what the call used.
    """

    def __init__(self, conflicts: int | None = DEFAULT_BUDGET) -> None:
        if conflicts is not None and conflicts < 0:
            raise ValueError("a budget is a number of conflicts >= 0")
        self.total = conflicts
        self.spent = 0

    @property
    def left(self) -> int | None:
        return None if self.total is None else max(self.total - self.spent, 0)

    @property
    def exhausted(self) -> bool:
        return self.total is not None and self.spent >= self.total

    def take(self, want: int | None) -> int | None:
        """The conflict limit of the next call: ``want`` (``None``: all), capped by what is left."""
        left = self.left
        if want is None:
            return left
        return want if left is None else min(want, left)

    def spend(self, conflicts: int) -> None:
        self.spent += max(int(conflicts), 0)


class Deadline:
    """A wall-clock limit from a fixed start (the command's), consulted by every phase.

    ``seconds=None`` never expires. :meth:`check` and :meth:`remaining` record
    the phase that asked (``consulted``), so that tests can see that every
    phase is bounded without depending on timing; ``fired`` says whether the
    limit stopped anything (then the result is not reproducible).
    """

    def __init__(
        self,
        seconds: float | None = None,
        *,
        start: float | None = None,
        clock: Callable[[], float] = time.perf_counter,
    ) -> None:
        self.clock = clock
        self.start = clock() if start is None else start
        self.seconds = seconds
        self.consulted: list[str] = []
        self.fired = False

    @property
    def at(self) -> float | None:
        return None if self.seconds is None else self.start + max(self.seconds, 0.0)

    def elapsed(self) -> float:
        return self.clock() - self.start

    def remaining(self, phase: str) -> float | None:
        """Seconds left (``None``: no limit), for a call that waits at most that long."""
        self._note(phase)
        at = self.at
        return None if at is None else max(at - self.clock(), 0.0)

    def check(self, phase: str) -> bool:
        """True, and the deadline is marked as fired, when the time is up."""
        self._note(phase)
        at = self.at
        if at is not None and self.clock() >= at:
            self.fired = True
        return self.fired

    def share(self, parts: int) -> Deadline:
        """A deadline for one of ``parts`` equal shares of the time left (same clock, same log)."""
        child = Deadline(None, start=self.clock(), clock=self.clock)
        left = self.remaining("share")
        child.seconds = None if left is None else left / max(parts, 1)
        child.consulted = self.consulted
        return child

    def _note(self, phase: str) -> None:
        if not self.consulted or self.consulted[-1] != phase:
            self.consulted.append(phase)
