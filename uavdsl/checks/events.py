"""The timeline of ground-truth events: which ones contradict or repeat earlier ones.

One walk over the events in step order (ties in source order) serves two
stages: the checks report the contradictions as errors (E502) before a
:class:`~uavdsl.model.Mission` exists, and lint reports the events that change
nothing as warnings (W106) on the finished mission. Keeping the walk in one
place keeps both reading of the timeline the same.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from uavdsl.model import Event, Point

__all__ = ["EventIssue", "event_issues"]


@dataclass(frozen=True)
class EventIssue:
    """One problem with one event: ``code`` is ``E502`` (contradiction) or ``W106`` (no effect)."""

    event: Event
    code: str
    message: str


def _pair_label(pair: tuple[Point, Point]) -> str:
    (ax, ay), (bx, by) = pair
    return f"({ax}, {ay}) -- ({bx}, {by})"


def event_issues(
    events: Sequence[Event],
    neighbours: Mapping[Point, tuple[Point, ...]] | None = None,
) -> list[EventIssue]:
    """Walk ``events`` (already sorted by step, stable) and report contradictions and no-ops.

    ``neighbours`` is the mission's neighbour map when it is known; with it, a
    ``block`` of two locations that are not a neighbour pair is reported as
    having no effect.
    """
    down: dict[str, int] = {}
    lost: dict[str, int] = {}
    aborted: dict[str, int] = {}
    blocked: dict[tuple[Point, Point], int] = {}
    issues: list[EventIssue] = []

    def issue(event: Event, code: str, message: str) -> None:
        issues.append(EventIssue(event, code, message))

    for ev in events:
        n = ev.step
        if ev.kind in ("fail", "abort", "lose", "divert"):
            for s in ev.subjects:
                if s in lost:
                    issue(
                        ev, "W106", f"`{s}` was lost at step {lost[s]}; `{ev.kind}` changes nothing"
                    )
                elif ev.kind == "fail":
                    if s in down:
                        issue(ev, "W106", f"`{s}` is already down since step {down[s]}")
                    else:
                        down[s] = n
                elif ev.kind == "abort":
                    if s in aborted:
                        issue(ev, "W106", f"`{s}` already aborted at step {aborted[s]}")
                    else:
                        aborted[s] = n
                elif ev.kind == "lose":
                    lost[s] = n
                else:  # divert: the UAV flies again, so a later abort stops it again
                    aborted.pop(s, None)
        elif ev.kind == "repair":
            for s in ev.subjects:
                if s in lost:
                    issue(ev, "E502", f"`{s}` was lost at step {lost[s]} and cannot be repaired")
                elif s not in down or down[s] >= n:
                    issue(
                        ev,
                        "E502",
                        f"`repair {s}` at step {n}, but `{s}` is not down before step {n}",
                    )
                else:
                    del down[s]
        elif ev.pair is not None:
            label = _pair_label(ev.pair)
            if ev.kind == "block":
                a, b = ev.pair
                if ev.pair in blocked:
                    issue(ev, "W106", f"{label} is already blocked since step {blocked[ev.pair]}")
                elif neighbours is not None and b not in neighbours.get(a, ()):
                    issue(
                        ev, "W106", f"{label} is not a neighbour pair; blocking it changes nothing"
                    )
                else:
                    blocked[ev.pair] = n
            elif ev.pair not in blocked or blocked[ev.pair] >= n:
                issue(
                    ev, "E502", f"`unblock` at step {n}, but {label} is not blocked before step {n}"
                )
            else:
                del blocked[ev.pair]
    return issues
