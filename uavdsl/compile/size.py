"""How big a compiled program would be, checked against documented limits before building it.

A legal mission can still be far too large to plan (10^4 locations with a
horizon of 1000 is legal). Rather than spend minutes and gigabytes in the
compiler and the grounder, :func:`check_program_size` counts the two things
that dominate the ground program and refuses, with numbers and a suggestion,
when either exceeds :mod:`uavdsl.limits`. Counting stops as soon as a limit
is passed, so the check itself stays cheap.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from uavdsl.checks.lint import earliest_arrival
from uavdsl.limits import MAX_POSITION_CELLS, MAX_RADIO_PAIRS
from uavdsl.model import Mission, pairs_within

__all__ = ["ProgramSize", "ProgramTooLarge", "check_program_size", "position_cells", "radio_pairs"]


@dataclass(frozen=True)
class ProgramSize:
    radio_pairs: int
    position_cells: int


class ProgramTooLarge(ValueError):
    """The mission is legal but its program would exceed a documented size limit."""

    def __init__(self, message: str, suggestion: str) -> None:
        super().__init__(message)
        self.message = message
        self.suggestion = suggestion


def radio_pairs(mission: Mission, stop_after: int | None = None) -> int:
    """Ordered pairs of distinct locations within radio range, counted up to ``stop_after``."""
    count = 0
    for _ in pairs_within(mission.locations, mission.radio_range):
        count += 2
        if stop_after is not None and count > stop_after:
            break
    return count


def position_cells(mission: Mission) -> int:
    """Sum over UAVs and steps ``0..horizon`` of the locations the UAV can have reached by then."""
    total = 0
    for start, uavs in Counter(mission.position[u] for u in mission.uavs).items():
        reached_at = Counter(earliest_arrival(mission, [start]).values())
        reachable = 0
        for step in range(mission.horizon + 1):
            reachable += reached_at.get(step, 0)
            total += uavs * reachable
    return total


def check_program_size(mission: Mission) -> ProgramSize:
    """The size of ``mission``'s program; raises :class:`ProgramTooLarge` past a limit."""
    pairs = radio_pairs(mission, stop_after=MAX_RADIO_PAIRS)
    if pairs > MAX_RADIO_PAIRS:
        raise ProgramTooLarge(
            f"the mission is too large to plan: more than {MAX_RADIO_PAIRS:,} pairs of "
            f"locations within radio range {mission.radio_range} "
            f"({len(mission.locations):,} locations; limit MAX_RADIO_PAIRS)",
            "use fewer locations (a coarser `waypoints ... step`), or a smaller radio range",
        )
    cells = position_cells(mission)
    if cells > MAX_POSITION_CELLS:
        raise ProgramTooLarge(
            f"the mission is too large to plan: {cells:,} (UAV, location, step) positions "
            f"up to horizon {mission.horizon} (limit MAX_POSITION_CELLS = "
            f"{MAX_POSITION_CELLS:,})",
            "lower the `horizon`, or use fewer locations or UAVs",
        )
    return ProgramSize(pairs, cells)
