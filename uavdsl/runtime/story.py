"""The story of a simulation in words, as data: what ``uavdsl simulate`` and the replay's log tell.

:func:`story` turns the step records of a simulation (the trace's step lines,
``docs/trace-format.md``, as :meth:`StepRecord.to_dict` writes them) into
:class:`StoryLine` values: the world's events, the pictures taken, handed over
between UAVs and delivered to the base, and, for every agent, what it noticed
(in words: "u2 lost contact with hb and r1-r7"), the plans it heard from its
partners when the mission shares them, how it explained it (its
hypotheses in canonical sorted order), its new plan in one line ("back to r4's
range, then to t3") and its notes. Steps at which none of that happens are
folded into one line ("steps 11-30: u3 holds at (6, 9)"), and so are steps at
which an agent only tells again what it told the step before (the same
surprise, the same explanation but for how many steps its lost transfers
span, the same new plan: a UAV waiting for a transfer that keeps failing): one
``repeated`` line then says it once, with its steps.

The command line and the replay page only format these lines, so both tell
the same story in the same words. The story is a pure function of its input:
same simulation, same lines.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from uavdsl.model import Mission, Point, squared_distance
from uavdsl.runtime.observation import ToldPlan
from uavdsl.runtime.report import SimulationReport

__all__ = [
    "StoryLine",
    "story",
    "report_story",
    "name_list",
    "noticed_text",
    "calls_text",
]

CALL_NAMES = {
    "unexpected": "reality check",
    "plan_check": "plan check",
    "expect": "expectation check",
    "explain": "explanation",
    "date": "explanation's dating",
    "goal_achieved": "goal check",
    "compute_plan": "replanning",
}
"""The reasoning functions (docs/agents.md) as the story names them."""


@dataclass(frozen=True)
class StoryLine:
    """One line of the story.

    ``step`` is the step it happens at (``last`` the end of a folded range of
    quiet steps, else equal to ``step``); ``who`` is a UAV's name or ``"world"``;
    ``kind`` says what the line tells (``quiet``, ``step``, ``event``, ``refused``,
    ``take``, ``handover``, ``delivery``, ``noticed``, ``heard``, ``replanned``, ``note``,
    ``stopped``, ``lost-link``, ``done``, ``repeated``); ``text`` is the sentence.
    ``details`` are what ``-v`` adds: the raw observations ``obs(...)`` of a
    ``noticed`` line, the full path of a ``replanned`` line.
    """

    step: int
    kind: str
    who: str
    text: str
    last: int | None = None
    details: tuple[str, ...] = ()

    @property
    def steps(self) -> str:
        """``step 13`` or ``steps 0-12``."""
        if self.last is None or self.last == self.step:
            return f"step {self.step}"
        return f"steps {self.step}-{self.last}"

    def to_dict(self) -> dict[str, Any]:
        return {
            "step": self.step,
            "last": self.step if self.last is None else self.last,
            "kind": self.kind,
            "who": self.who,
            "text": self.text,
            "details": list(self.details),
        }


class _Call(Protocol):
    function: str
    step: int
    status: str


# -- names ---------------------------------------------------------------------------------------


def _natural(name: str) -> tuple[Any, ...]:
    """Sort key that puts r2 before r10."""
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name))


_NUMBERED = re.compile(r"^(.*?)(\d+)$")


def _runs(names: Sequence[str]) -> list[str]:
    """r1, r2, r3, r5 -> ["r1-r3", "r5"]: runs of three or more consecutive numbers compressed."""
    out: list[str] = []
    run: list[tuple[str, int, str]] = []

    def flush() -> None:
        if len(run) >= 3:
            out.append(f"{run[0][2]}-{run[-1][2]}")
        else:
            out.extend(n for _, _, n in run)
        run.clear()

    for name in names:
        m = _NUMBERED.match(name)
        if m is None:
            flush()
            out.append(name)
            continue
        prefix, number = m.group(1), int(m.group(2))
        if run and not (run[-1][0] == prefix and run[-1][1] + 1 == number):
            flush()
        run.append((prefix, number, name))
    flush()
    return out


def name_list(names: Iterable[str], order: Sequence[str] = ()) -> str:
    """Names in words, ranges compressed: ``hb and r1-r7``, ``t1, t2 and t3``... ``t1-t3``.

    ``order`` is the mission's order of names (base, relays, targets, UAVs); names
    not in it follow, naturally sorted.
    """
    rank = {n: i for i, n in enumerate(order)}
    items = sorted(set(names), key=lambda n: (rank.get(n, len(rank)), _natural(n)))
    return _and(_runs(items))


def _and(parts: Sequence[str]) -> str:
    if len(parts) <= 1:
        return "".join(parts)
    return ", ".join(parts[:-1]) + " and " + parts[-1]


def _order(mission: Mission) -> tuple[str, ...]:
    return (mission.base, *mission.relays, *mission.targets, *mission.uavs)


def _place(mission: Mission, p: Sequence[int]) -> str:
    return mission.place_label((p[0], p[1]))


# -- observations in words -----------------------------------------------------------------------

_OBS = re.compile(r"^obs\((\w+)\((.*)\),(true|false),(\d+)\)$")


def _args(text: str) -> list[Any]:
    """``u2,(18,18)`` -> ["u2", (18, 18)]."""
    out: list[Any] = []
    for m in re.finditer(r"\((-?\d+),(-?\d+)\)|([^,()]+)", text):
        out.append((int(m.group(1)), int(m.group(2))) if m.group(3) is None else m.group(3))
    return out


def _lost(observations: Sequence[str]) -> frozenset[str]:
    """The nodes whose contact the observations say was lost."""
    out = set()
    for text in observations:
        m = _OBS.match(text)
        if m and m.group(1) == "in_contact" and m.group(3) == "false":
            args = _args(m.group(2))
            if len(args) == 2:
                out.add(args[1])
    return frozenset(out)


def noticed_text(
    mission: Mission,
    uav: str,
    observations: Sequence[str],
    known: frozenset[str] | None = None,
) -> str:
    """What ``uav``'s unexpected observations say, in words (without the subject).

    ``lost contact with hb and r1-r7 and does not see u2 at (18, 18)``. ``known``
    is the set of lost contacts the agent already told: the same set again is not
    news, and is left out (``-v`` still shows the raw observations). Pictures are
    told once per holder and kind (``holds t1, t3 and t6-t8``, ``learns that hb
    has t1 and t2``). An observation that is not in the paper's
    ``obs(F,true|false,S)`` form is quoted.
    """
    lost: list[str] = []
    found: list[str] = []
    seen: dict[str, list[Point]] = {}
    missing: dict[str, list[Point]] = {}
    pictures: dict[tuple[str, bool], list[str]] = {}
    parts: list[str] = []
    tail: list[str] = []
    for text in observations:
        m = _OBS.match(text)
        if m is None:
            tail.append(text)
            continue
        fluent, args, value = m.group(1), _args(m.group(2)), m.group(3) == "true"
        if fluent == "in_contact" and len(args) == 2:
            (found if value else lost).append(args[1])
        elif fluent == "at" and len(args) == 2 and args[0] == uav:
            parts.append(f"finds itself at {_place(mission, args[1])}")
        elif fluent == "at" and len(args) == 2:
            (seen if value else missing).setdefault(args[0], []).append(args[1])
        elif fluent == "down" and args == [uav]:
            parts.append("finds its radio down" if value else "finds its radio working")
        elif fluent == "has" and len(args) == 2:
            pictures.setdefault((args[0], value), []).append(args[1])
        else:
            tail.append(text)
    order = _order(mission)
    words: list[str] = []
    if lost and (frozenset(lost) != known or len(observations) == len(lost)):
        words.append(f"lost contact with {name_list(lost, order)}")
    if found:
        words.append(f"is in contact with {name_list(found, order)}")
    for v in sorted(set(seen) | set(missing), key=_natural):
        where = [_place(mission, p) for p in seen.get(v, [])]
        absent = [_place(mission, p) for p in missing.get(v, [])]
        if where and absent:
            words.append(f"sees {v} at {_and(where)}, not at {_and(absent)}")
        elif where:
            words.append(f"sees {v} at {_and(where)}")
        else:
            words.append(f"does not see {v} at {_or(absent)}")
    words.extend(parts)
    rank = {n: i for i, n in enumerate(order)} | {uav: -1}  # its own pictures first
    for (node, value), targets in sorted(
        pictures.items(), key=lambda item: (rank.get(item[0][0], len(rank)), not item[0][1])
    ):
        held = name_list(targets, order)
        if node == uav:
            words.append(f"{'holds' if value else 'lacks'} {held}")
        else:
            words.append(f"learns that {node} {'has' if value else 'lacks'} {held}")
    words.extend(f"observes {t}" for t in tail)
    return _and(words)


def _or(parts: Sequence[str]) -> str:
    if len(parts) <= 1:
        return "".join(parts)
    if len(parts) > 3:
        return f"any of {len(parts)} places it expected"
    return ", ".join(parts[:-1]) + " or " + parts[-1]


def _hypotheses(explanation: Sequence[str]) -> list[str]:
    """The explanation in canonical order: by action, then naturally by argument."""
    return sorted(explanation, key=_natural)


def _explanation_text(explanation: Sequence[str]) -> str:
    """The hypotheses in canonical order, one that recurs at several steps told once.

    A lost transfer, for one, can be hypothesized at every step of a wait:
    ``lost_transfer(hb,t2) at 3 steps`` rather than the same term three times.
    """
    hyps = _hypotheses(explanation)
    if not hyps:
        return "nothing"
    counts: dict[str, int] = {}
    for h in hyps:
        counts[h] = counts.get(h, 0) + 1
    return ", ".join(h if n == 1 else f"{h} at {n} steps" for h, n in counts.items())


# -- plans in words ------------------------------------------------------------------------------


def _believed_down(explanation: Sequence[str] | None) -> set[str]:
    out = set()
    for h in explanation or ():
        m = re.match(r"^break\((\w+)\)$", h)
        if m:
            out.add(m.group(1))
    return out


def _deviating(explanation: Sequence[str] | None) -> set[str]:
    out = set()
    for h in explanation or ():
        m = re.match(r"^(?:aborted|unpredictable|lost)\((\w+)\)$", h)
        if m:
            out.add(m.group(1))
    return out


class _Planner:
    """Describes one agent's new plan from what that agent believes."""

    def __init__(self, mission: Mission, plan: Mapping[str, Sequence[Point]]) -> None:
        self.mission = mission
        self.plan = plan
        self.told: dict[tuple[str, str], ToldPlan] = {}
        """(listener, teller) -> the last plan it heard (plan sharing)."""
        self.r2 = mission.radio_range**2
        self.fixed = (mission.base, *mission.relays)

    def reach(self, p: Point, down: set[str]) -> str | None:
        """The nearest fixed radio node believed up within radio range of ``p``."""
        best = None
        for n in self.fixed:
            if n in down:
                continue
            d = squared_distance(p, self.mission.position[n])
            if d <= self.r2 and (best is None or d < best[0]):
                best = (d, n)
        return None if best is None else best[1]

    def planned(self, me: str, uav: str, step: int) -> Point:
        """Where ``me`` expects ``uav`` at ``step``: on the plan it heard, or the mission plan."""
        told = self.told.get((me, uav))
        if told is not None:
            return told.at(step)
        path = self.plan.get(uav) or (self.mission.position[uav],)
        return path[min(step, len(path) - 1)]

    def meets(self, me: str, p: Point, step: int, deviating: set[str]) -> str | None:
        for v in self.mission.uavs:
            if v == me or v in deviating:
                continue
            if squared_distance(p, self.planned(me, v, step)) <= self.r2:
                return v
        return None

    def describe(
        self, me: str, step: int, path: Sequence[Point], explanation: Sequence[str] | None
    ) -> str:
        """``back to r4's range, then out to (15, 21) to meet u1, then back to r4's range``."""
        m = self.mission
        down, deviating = _believed_down(explanation), _deviating(explanation)
        if len(path) <= 1 or all(p == path[0] for p in path):
            return f"stays at {m.place_label(path[0])}" if path else "stays"
        targets = {m.position[t]: t for t in reversed(m.targets)}
        base = m.position[m.base]
        # Segments of the path (after its first point) in and out of the fixed nodes' reach.
        segments: list[tuple[str | None, list[tuple[int, Point]]]] = []
        for k, p in enumerate(path[1:], start=1):
            r = self.reach(p, down)
            if segments and (segments[-1][0] is None) == (r is None):
                segments[-1][1].append((k, p))
            else:
                segments.append((r, [(k, p)]))
        phrases: list[str] = []
        was_in = self.reach(path[0], down) is not None
        for i, (r, points) in enumerate(segments):
            last = i == len(segments) - 1
            visits = [targets[p] for _, p in points if p in targets]
            visits = list(dict.fromkeys(visits))
            end = points[-1][1]
            if visits:
                phrase = f"to {_and(visits)}"
            elif r is not None and not was_in:
                phrase = f"back to {r}'s range"
                if last and end != base:
                    phrase += f" at {m.place_label(end)}"
            elif r is None:
                k, far = max(points, key=lambda kp: (squared_distance(kp[1], base), -kp[0]))
                phrase = f"out to {m.place_label(far)}"
                who = next(
                    (w for s, q in points if (w := self.meets(me, q, step + s, deviating))), None
                )
                if who is not None:
                    phrase += f" to meet {who}"
            else:
                phrase = f"to {m.place_label(end)}" if last else ""
            if last and end == base and not phrase.startswith(f"to {m.base}"):
                phrase = f"{phrase}, then home to {m.base}" if phrase else f"home to {m.base}"
            if phrase:
                phrases.append(phrase)
            was_in = r is not None
        return ", then ".join(phrases) if phrases else f"to {m.place_label(path[-1])}"


# -- notes ---------------------------------------------------------------------------------------


def _note_lines(mission: Mission, uav: str, note: str, step: int) -> list[StoryLine]:
    """An agent's note in words; the parts of a note are separated by ``; ``."""
    out = []
    parts = note.split("; ")
    i = 0
    while i < len(parts):
        part = parts[i]
        following = parts[i + 1] if i + 1 < len(parts) else ""
        if part.startswith("goal achieved as far as it knows"):
            text = f"{uav} is done: the goal is achieved, as far as it knows"
            out.append(StoryLine(step, "done", uav, text))
        elif part == "no plan found: flying towards the base":
            out.append(StoryLine(step, "lost-link", uav, f"{uav} finds no plan: it flies home"))
        elif part in ("no plan found", "its radio is down") and following.startswith("lost link"):
            why = f"{uav} finds no plan" if part == "no plan found" else f"{uav}'s radio is down"
            what = _lost_link(mission, following)
            out.append(StoryLine(step, "lost-link", uav, f"{why}: it lost its link, {what}"))
            i += 1
        elif part.startswith("lost link"):
            text = f"{uav} lost its link: {_lost_link(mission, part)}"
            out.append(StoryLine(step, "lost-link", uav, text))
        elif part == "its radio works again":
            again = f"{uav}'s radio works again"
            if following == "replanning":
                again += ": it replans"
                i += 1
            out.append(StoryLine(step, "note", uav, again))
        else:
            out.append(StoryLine(step, "note", uav, f"{uav}: {part}"))
        i += 1
    return out


def _heard_line(
    mission: Mission,
    uav: str,
    step: int,
    heard: Sequence[Mapping[str, Any]],
    made: Mapping[tuple[str, int], Sequence[Point]],
) -> StoryLine:
    """``u2 hears u1's plans of steps 6 and 15 and that u3 stays at (6, 9)`` (plan sharing)."""
    steps: dict[str, list[int]] = {}
    for h in heard:
        steps.setdefault(h["uav"], []).append(h["step"])
    parts = []
    for teller, at in steps.items():
        path = made.get((teller, at[0]), ())
        if len(at) == 1 and len(set(path)) == 1:
            parts.append(f"that {teller} stays at {mission.place_label(path[0])}")
        elif len(at) == 1:
            parts.append(f"{teller}'s plan of step {at[0]}")
        else:
            parts.append(f"{teller}'s plans of steps {_and([str(s) for s in at])}")
    return StoryLine(step, "heard", uav, f"{uav} hears {_and(parts)}")


def _lost_link(mission: Mission, part: str) -> str:
    """``lost link: returns to the base`` -> ``returning to hb``."""
    if "hold" in part:
        return "holding where it is"
    if "return" in part:
        return f"returning to {mission.base}"
    return part.removeprefix("lost link: ")


def calls_text(calls: Sequence[_Call]) -> str:
    """Statistics of reasoning calls: ``reality check sat 3 ms, replanning optimum 150 ms``."""
    parts = []
    for c in calls:
        extra = []
        seconds = getattr(c, "seconds", None)
        if seconds is not None:
            extra.append(f"{seconds * 1000:.0f} ms")
        conflicts = getattr(c, "conflicts", None)
        if conflicts:
            extra.append(f"{conflicts} conflicts")
        name = CALL_NAMES.get(c.function, c.function)
        parts.append(f"{name} {c.status}" + (f" ({', '.join(extra)})" if extra else ""))
    return ", ".join(parts)


def _stopped_lines(uav: str, step: int, calls: Sequence[_Call]) -> list[StoryLine]:
    """A line for every reasoning call of ``uav`` at ``step`` that a limit stopped."""
    out = []
    for c in calls:
        name = CALL_NAMES.get(c.function, c.function)
        if c.status.startswith("budget"):
            text = f"{uav}'s {name} stopped at its budget"
        elif c.status.startswith("timeout"):
            text = f"{uav}'s {name} stopped at its wall-clock limit (not reproducible)"
        else:
            continue
        if c.status.endswith("-model"):
            text += ", with the best answer found so far"
        out.append(StoryLine(step, "stopped", uav, text))
    return out


# -- the story -----------------------------------------------------------------------------------


def _event_text(mission: Mission, ev: Mapping[str, Any]) -> str:
    kind = ev.get("kind", "")
    subjects = list(ev.get("subjects", []))
    who = name_list(subjects, _order(mission))
    many = len(subjects) > 1
    if subjects and all(n in mission.relays for n in subjects):
        who = f"{'relays' if many else 'relay'} {who}"
    radios = kind in ("fail", "repair") and subjects and all(n in mission.uavs for n in subjects)
    if radios:  # a UAV's radio fails; the UAV flies on
        who = f"the radios of {who}" if many else f"{who}'s radio"
    if kind == "fail":
        return f"{who} {'fail' if many else 'fails'}"
    if kind == "repair":
        return f"{who} {'are' if many else 'is'} repaired"
    if kind == "abort":
        return f"{who} {'abort' if many else 'aborts'}"
    if kind == "lose":
        return f"{who} {'are' if many else 'is'} lost"
    if kind == "divert" and ev.get("place") is not None:
        return f"{who} {'are' if many else 'is'} diverted to {_place(mission, ev['place'])}"
    if kind in ("block", "unblock") and ev.get("pair") is not None:
        a, b = ev["pair"]
        return f"{_place(mission, a)} -- {_place(mission, b)} {kind}ed"
    return " ".join(p for p in (kind, ", ".join(subjects)) if p)


def _group(rec: Mapping[str, Any], node: str) -> set[str]:
    for g in rec.get("contact", []):
        if node in g:
            return set(g)
    return {node}


def _path_through(rec: Mapping[str, Any], start: str, goal: str) -> list[str]:
    """The nodes of a shortest chain of links from ``start`` to ``goal`` (both included)."""
    adjacent: dict[str, list[str]] = {}
    for a, b in rec.get("links", []):
        adjacent.setdefault(a, []).append(b)
        adjacent.setdefault(b, []).append(a)
    before: dict[str, str | None] = {start: None}
    queue = [start]
    for node in queue:
        if node == goal:
            break
        for n in sorted(adjacent.get(node, []), key=_natural):
            if n not in before:
                before[n] = node
                queue.append(n)
    if goal not in before:
        return []
    chain = [goal]
    while (prev := before[chain[-1]]) is not None:
        chain.append(prev)
    return chain[::-1]


def _pictures(
    mission: Mission, rec: Mapping[str, Any], prev: Mapping[str, Any] | None
) -> list[StoryLine]:
    """Pictures taken, handed over between UAVs and delivered to the base at one step."""
    step = rec["step"]
    sites = {t: tuple(mission.position[t]) for t in mission.targets}
    base_has = set(rec.get("base_pictures", []))
    now = {u: set(s.get("pictures", [])) for u, s in rec["uavs"].items()}
    before = (
        {u: set(s.get("pictures", [])) for u, s in prev["uavs"].items()}
        if prev is not None
        else {u: set() for u in now}
    )
    took: dict[str, set[str]] = {}
    for u in mission.uavs:
        at = tuple(rec["uavs"][u]["at"])
        took[u] = {t for t in now[u] - before.get(u, set()) if sites[t] == at}
    lines: list[StoryLine] = []
    for u in mission.uavs:
        if took[u]:
            lines.append(
                StoryLine(step, "take", u, f"{u} takes {name_list(took[u], mission.targets)}")
            )
    # Handovers: a UAV gains a picture it did not take from a UAV in contact that held it
    # (or took it now). Pictures the base already has are not worth telling.
    gifts: dict[tuple[tuple[str, ...], str], set[str]] = {}
    for u in mission.uavs:
        group = _group(rec, u)
        for t in sorted(now[u] - before.get(u, set()) - took[u] - base_has):
            givers = tuple(
                v
                for v in mission.uavs
                if v != u and v in group and (t in before.get(v, set()) or t in took[v])
            )
            gifts.setdefault((givers, u), set()).add(t)
    # The same pictures from the same givers to several UAVs: one line ("u1 passes t4 to
    # u2-u4"), told where its first receiver's would have been.
    receivers: dict[tuple[tuple[str, ...], frozenset[str]], list[str]] = {}
    for (givers, u), ts in gifts.items():
        receivers.setdefault((givers, frozenset(ts)), []).append(u)
    for (givers, ts), to in receivers.items():
        giver = name_list(givers, mission.uavs) if givers else "the network"
        verb = "pass" if len(givers) > 1 else "passes"
        pictures, whom = name_list(ts, mission.targets), name_list(to, mission.uavs)
        lines.append(StoryLine(step, "handover", to[0], f"{giver} {verb} {pictures} to {whom}"))
    new = [t for t, s in rec.get("received", {}).items() if s == step]
    deliveries: dict[str, list[str]] = {}
    for t in sorted(new, key=mission.targets.index):
        holders = [
            v
            for v in mission.uavs
            if v in _group(rec, mission.base) and (t in before.get(v, set()) or t in took[v])
        ]
        how = ""
        if holders:
            # The holder nearest to the base (fewest links) delivers; UAVs on the way bridge it.
            chains = [_path_through(rec, v, mission.base) for v in holders]
            chain = min((c for c in chains if c), key=len, default=[holders[0]])
            bridges = [n for n in chain[1:-1] if n in mission.uavs]
            how = f" from {chain[0]}" + (f" through {_and(bridges)}" if bridges else "")
        deliveries.setdefault(how, []).append(t)
    for how, ts in deliveries.items():
        text = f"the base receives {name_list(ts, mission.targets)}{how}"
        lines.append(StoryLine(step, "delivery", "world", text))
    return lines


def _positions(mission: Mission, rec: Mapping[str, Any]) -> str:
    parts = []
    for u in mission.uavs:
        s = rec["uavs"][u]
        status = s.get("status", "active")
        flag = "" if status in ("active", "done") else f" [{status}]"
        parts.append(f"{u} at {_place(mission, s['at'])}{flag}")
    return ", ".join(parts)


def _quiet(
    mission: Mission, run: Sequence[Mapping[str, Any]], before: Mapping[str, Any] | None
) -> StoryLine:
    first, last = run[0], run[-1]
    start = before if before is not None else first
    parts = []
    for u in mission.uavs:
        a = tuple(start["uavs"][u]["at"])
        b = tuple(last["uavs"][u]["at"])
        moved = a != b or any(tuple(r["uavs"][u]["at"]) != a for r in run)
        status = last["uavs"][u].get("status", "active")
        flag = "" if status in ("active", "done") else f" [{status}]"
        if moved:
            parts.append(f"{u} flies {mission.place_label(a)} -> {mission.place_label(b)}{flag}")
        else:
            parts.append(f"{u} holds at {mission.place_label(a)}{flag}")
    step, end = first["step"], last["step"]
    return StoryLine(step, "quiet", "world", ", ".join(parts), last=end)


_SPAN = re.compile(r" at \d+ steps")
_REPEATABLE = frozenset({"unexpected", "explanation", "replanned"})


def _signature(block: Sequence[StoryLine]) -> tuple[tuple[str, str], ...] | None:
    """What an agent's lines at a step say, but for the spans of recurring hypotheses;
    ``None`` when they tell more than a surprise, its explanation and a new plan."""
    if not block or any(line.kind not in _REPEATABLE for line in block):
        return None
    return tuple((line.kind, _SPAN.sub("", line.text)) for line in block)


def _repeated(uav: str, first: int, last: int, block: Sequence[StoryLine]) -> StoryLine:
    """One line for steps ``first``..``last`` at which ``uav`` told ``block`` again."""
    said = "; ".join(line.text.removeprefix(uav + " ") for line in block)
    details = tuple(d for line in block for d in line.details)
    return StoryLine(
        first,
        "repeated",
        uav,
        f"{uav}, steps {first}-{last}, again at every step: {said}",
        last=last,
        details=details,
    )


def story(
    mission: Mission,
    plan: Mapping[str, Sequence[Point]],
    steps: Sequence[Mapping[str, Any]],
    calls: Mapping[str, Sequence[_Call]] | None = None,
) -> tuple[StoryLine, ...]:
    """The story of a simulation, step by step; see the module docstring.

    ``steps`` are the trace's step lines; ``plan`` is the mission plan (every UAV's
    path), which the agents assume the others follow; ``calls`` are each agent's
    reasoning calls (:class:`~uavdsl.runtime.reasoning.CallStats`, when known), so
    that a call stopped by its budget or its wall-clock limit is told at its step.
    Every step with something to tell gets a ``step`` line (where the UAVs are)
    followed by its lines; runs of other steps get one ``quiet`` line.
    """
    planner = _Planner(mission, plan)
    stopped: dict[int, list[StoryLine]] = {}
    for u, cs in sorted((calls or {}).items()):
        for c in cs:
            for line in _stopped_lines(u, c.step, [c]):
                stopped.setdefault(c.step, []).append(line)
    out: list[StoryLine] = []
    run: list[Mapping[str, Any]] = []
    run_before: Mapping[str, Any] | None = None
    prev: Mapping[str, Any] | None = None
    beliefs: dict[str, list[str]] = {}
    noticed: dict[str, frozenset[str]] = {}
    made: dict[tuple[str, int], Sequence[Point]] = {}
    """(UAV, step) -> the plan it made then (a stay once done): what partners may hear."""
    told: dict[str, tuple[int, tuple[tuple[str, str], ...] | None]] = {}
    """Each agent's last step with lines, and their signature."""
    repeats: dict[str, tuple[int, int, list[StoryLine]]] = {}
    """Agents telling the same again, over the current quiet run: first, last step, lines."""

    def flush() -> None:
        out.append(_quiet(mission, run, run_before))
        for u in sorted(repeats, key=mission.uavs.index):
            out.append(_repeated(u, *repeats[u]))
        repeats.clear()

    for rec in steps:
        step = rec["step"]
        lines: list[StoryLine] = []
        blocks: dict[str, list[StoryLine]] = {}
        for ev in rec.get("events", []):
            lines.append(StoryLine(step, "event", "world", _event_text(mission, ev)))
        for u in rec.get("refused", []):
            lines.append(
                StoryLine(
                    step,
                    "refused",
                    u,
                    f"{u}'s move was refused (not a usable neighbour pair): it stayed",
                )
            )
        lines.extend(_pictures(mission, rec, prev))
        done: list[StoryLine] = []
        for u in sorted(rec.get("agents", {}), key=mission.uavs.index):
            a = rec["agents"][u]
            told_before = len(lines)
            unexpected = list(a.get("unexpected", []))
            explanation = a.get("explanation")
            if explanation is not None:
                beliefs[u] = list(explanation)
            for h in a.get("heard", []):
                path = made.get((h["uav"], h["step"])) or (mission.position[h["uav"]],)
                planner.told[(u, h["uav"])] = ToldPlan(h["uav"], h["step"], tuple(path))
            if a.get("heard"):
                lines.append(_heard_line(mission, u, step, a["heard"], made))
            if unexpected:
                said = noticed_text(mission, u, unexpected, known=noticed.get(u))
                noticed[u] = _lost(unexpected) or noticed.get(u, frozenset())
                lines.append(
                    StoryLine(step, "unexpected", u, f"{u} {said}", details=tuple(unexpected))
                )
            if explanation is not None:
                said = _explanation_text(explanation)
                if not explanation and a.get("heard"):
                    # The plans just heard account for what it saw: no event is needed.
                    tellers = _and([f"{v}'s" for v in dict.fromkeys(h["uav"] for h in a["heard"])])
                    said = f"{tellers} plan{'s' if len(a['heard']) > 1 else ''} alone"
                lines.append(StoryLine(step, "explanation", u, f"{u} explains it by {said}"))
            notes = _note_lines(mission, u, a["note"], step) if a.get("note") else []
            fallback = any(n.kind == "lost-link" for n in notes)
            if a.get("replanned") and not fallback:
                path = [tuple(p) for p in a.get("plan") or []]
                words = planner.describe(u, step, path, beliefs.get(u)) if path else "no moves"
                full = " -> ".join(mission.place_label(p) for p in path)
                lines.append(
                    StoryLine(step, "replanned", u, f"{u} replans: {words}", details=(full,))
                )
            for n in notes:
                (done if n.kind == "done" else lines).append(n)
            if a.get("replanned"):
                made[(u, step)] = [tuple(p) for p in a.get("plan") or []]
            elif any(n.kind == "done" for n in notes):
                made[(u, step)] = [tuple(rec["uavs"][u]["at"])]
            if len(lines) > told_before:
                blocks[u] = lines[told_before:]
        world = [line for line in lines if line.who == "world"] + stopped.get(step, []) + done
        signatures = {u: _signature(block) for u, block in blocks.items()}
        again = (
            bool(blocks)
            and not world
            and all(
                sig is not None and told.get(u) == (step - 1, sig) for u, sig in signatures.items()
            )
        )
        told.update({u: (step, sig) for u, sig in signatures.items()})
        if again:
            # Told the step before, word for word: the step joins the quiet run.
            for u, block in blocks.items():
                first = repeats[u][0] if u in repeats else step
                repeats[u] = (first, step, block)
            lines = []
        lines.extend(stopped.get(step, []))
        if len(done) > 1:
            who = _and([n.who for n in done])
            done = [
                StoryLine(
                    step,
                    "done",
                    "world",
                    f"{who} are done: the goal is achieved, as far as they know",
                )
            ]
        lines.extend(done)
        if lines:
            if run:
                flush()
                run = []
            out.append(StoryLine(step, "step", "world", _positions(mission, rec)))
            out.extend(lines)
        else:
            if not run:
                run_before = prev
            run.append(rec)
        prev = rec
    if run:
        flush()
    return tuple(out)


def report_story(report: SimulationReport) -> tuple[StoryLine, ...]:
    """:func:`story` of a :class:`~uavdsl.runtime.report.SimulationReport`, calls included."""
    return story(
        report.mission,
        report.plan,
        [s.to_dict() for s in report.steps],
        {u: a.calls for u, a in report.agents.items()},
    )
