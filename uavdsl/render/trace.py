"""Reading simulation traces (``docs/trace-format.md``, ``uavdsl-trace/1``) for replays.

A trace is the replay's input contract. :func:`parse_trace` checks every line
against the documented format and returns it normalised (every optional key
present, lists sorted as documented), so the replay page needs no defaults;
a line that does not follow the format becomes a :class:`MissionError`
located at that line of the trace file. :func:`trace_problems` then checks
that the trace belongs to the mission it is drawn over.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from uavdsl import documents, limits
from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.model import Mission, Point
from uavdsl.render.codes import BAD_TRACE, TRACE_MISMATCH

__all__ = ["TRACE_FORMAT", "MAX_TRACE_BYTES", "Trace", "parse_trace", "trace_problems"]

TRACE_FORMAT = "uavdsl-trace/1"
MAX_TRACE_BYTES = limits.MAX_TRACE_BYTES
"""Largest trace read; the whole trace is embedded in the replay page."""

UAV_STATUSES = ("active", "aborted", "lost", "diverted", "done", "lost-link")


@dataclass(frozen=True)
class Trace:
    """A parsed trace: the header, one record per step (step ``i`` at index ``i``), the summary.

    ``lines`` gives the trace-file line of each step, for diagnostics.
    ``summary`` is ``None`` for a trace that stops before its summary line (a
    simulation that was interrupted can still be replayed).
    """

    file: str
    header: Mapping[str, Any]
    steps: tuple[Mapping[str, Any], ...]
    summary: Mapping[str, Any] | None
    lines: tuple[int, ...]

    def step(self, n: int) -> Mapping[str, Any]:
        return self.steps[n]

    def to_dict(self) -> dict[str, Any]:
        """The normalised trace as one JSON-ready value (what the replay page embeds)."""
        return {"header": dict(self.header), "steps": list(self.steps), "summary": self.summary}


class _Bad(Exception):
    """A format problem inside one line; turned into a located diagnostic by the caller."""

    def __init__(self, message: str, column: int = 1) -> None:
        super().__init__(message)
        self.column = column


def _need(obj: Mapping[str, Any], key: str, kind: type | tuple[type, ...], where: str) -> Any:
    if key not in obj:
        raise _Bad(f"{where}: missing key {key!r}")
    value = obj[key]
    if not isinstance(value, kind) or isinstance(value, bool) and kind is not bool:
        raise _Bad(f"{where}: {key!r} must be {_kind_name(kind)}, got {value!r:.60}")
    return value


def _kind_name(kind: type | tuple[type, ...]) -> str:
    names = {str: "a string", int: "an integer", list: "a list", dict: "an object", bool: "a bool"}
    kinds = kind if isinstance(kind, tuple) else (kind,)
    return " or ".join(names.get(k, k.__name__) for k in kinds)


def _point(value: Any, where: str) -> list[int]:
    try:
        return list(documents.need_point(value, where))
    except documents.DocumentError as exc:
        raise _Bad(exc.message) from None


def _int(value: Any, where: str, low: int, high: int) -> int:
    try:
        return documents.need_int(value, where, low, high)
    except documents.DocumentError as exc:
        raise _Bad(exc.message) from None


def _names(value: Any, where: str) -> list[str]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise _Bad(f"{where}: expected a list of names, got {value!r:.60}")
    return sorted(value)


def _objects(header: Mapping[str, Any], key: str, place: str) -> list[dict[str, Any]]:
    out = []
    for i, entry in enumerate(_need(header, key, list, "header")):
        where = f"header {key}[{i}]"
        if not isinstance(entry, dict):
            raise _Bad(f"{where}: expected an object with 'name' and {place!r}")
        out.append(
            {"name": _need(entry, "name", str, where), place: _point(entry.get(place), where)}
        )
    return out


def _header(obj: Any) -> dict[str, Any]:
    if not isinstance(obj, dict):
        raise _Bad("the header is a JSON object")
    if obj.get("format") != TRACE_FORMAT:
        raise _Bad(f"'format' must be {TRACE_FORMAT!r}, got {obj.get('format')!r:.60}")
    base = _need(obj, "base", dict, "header")
    header: dict[str, Any] = {
        "format": TRACE_FORMAT,
        "mission": _need(obj, "mission", str, "header"),
        "strategy": obj.get("strategy") if isinstance(obj.get("strategy"), str) else None,
        "seed": None if obj.get("seed") is None else _int(obj["seed"], "header seed", 0, 2**32 - 1),
        "base": {
            "name": _need(base, "name", str, "header base"),
            "at": _point(base.get("at"), "header base"),
        },
        "relays": _objects(obj, "relays", "at"),
        "targets": _objects(obj, "targets", "at"),
        "uavs": _objects(obj, "uavs", "start"),
        "locations": [_point(p, "header locations") for p in obj.get("locations") or []],
    }
    for key in ("horizon", "radio_range", "move_range", "sensing_range"):
        value = obj.get(key)
        in_range = type(value) is int and 0 <= value <= limits.MAX_RANGE
        header[key] = value if in_range else None
    network = obj.get("network")
    header["network"] = dict(network) if isinstance(network, dict) else None
    plan = obj.get("plan") or {}
    if not isinstance(plan, dict):
        raise _Bad("header: 'plan' maps each UAV to its path")
    header["plan"] = {
        str(u): [_point(p, f"header plan {u}") for p in _need(plan, u, list, "header plan")]
        for u in sorted(plan)
    }
    return header


def _pairs(value: Any, where: str) -> list[list[str]]:
    if not isinstance(value, list):
        raise _Bad(f"{where}: expected a list of pairs")
    out = []
    for pair in value:
        if not (
            isinstance(pair, list) and len(pair) == 2 and all(isinstance(n, str) for n in pair)
        ):
            raise _Bad(f"{where}: a pair is [name, name], got {pair!r:.60}")
        out.append(sorted(pair))
    return sorted(out)


def _step(obj: Any, expected: int) -> dict[str, Any]:
    if not isinstance(obj, dict):
        raise _Bad("a step line is a JSON object")
    step = _int(_need(obj, "step", int, "step line"), "step line: 'step'", 0, limits.MAX_HORIZON)
    if step != expected:
        raise _Bad(f"expected step {expected} here, got step {step} (steps are in order from 0)")
    where = f"step {step}"
    uavs = {}
    for name, entry in sorted(_need(obj, "uavs", dict, where).items()):
        w = f"{where} uav {name}"
        if not isinstance(entry, dict):
            raise _Bad(f"{w}: expected an object")
        status = entry.get("status", "active")
        if status not in UAV_STATUSES:
            raise _Bad(f"{w}: status must be one of {', '.join(UAV_STATUSES)}, got {status!r:.60}")
        radio = entry.get("radio", True)
        if not isinstance(radio, bool):
            raise _Bad(f"{w}: 'radio' must be true or false")
        uavs[name] = {
            "at": _point(entry.get("at"), w),
            "status": status,
            "radio": radio,
            "pictures": _names(entry.get("pictures", []), w + " pictures"),
        }
    holders = obj.get("holders") or {}
    if not isinstance(holders, dict):
        raise _Bad(f"{where}: 'holders' maps radio nodes to targets")
    received = obj.get("received") or {}
    if not isinstance(received, dict) or not all(
        type(v) is int and 0 <= v <= limits.MAX_HORIZON for v in received.values()
    ):
        raise _Bad(f"{where}: 'received' maps targets to steps (0..{limits.MAX_HORIZON})")
    contact = obj.get("contact") or []
    if not isinstance(contact, list):
        raise _Bad(f"{where}: 'contact' is a list of groups")
    return {
        "step": step,
        "uavs": uavs,
        "down": _names(obj.get("down", []), where + " down"),
        "blocked": _blocked(obj.get("blocked", []), where),
        "links": _pairs(obj.get("links", []), where + " links"),
        "contact": sorted((_names(g, where + " contact") for g in contact), key=lambda g: g[:1]),
        "holders": {n: _names(ts, f"{where} holders {n}") for n, ts in sorted(holders.items())},
        "base_pictures": _names(obj.get("base_pictures", []), where + " base_pictures"),
        "received": dict(sorted(received.items())),
        "events": _events(obj.get("events", []), where),
        "refused": _strings(obj.get("refused", []), where + " refused"),
        "agents": _agents(obj.get("agents", {}), where),
        "network": _network(obj.get("network"), where),
    }


_COUNTERS = ("offered", "sent", "lost", "delivered", "dropped")


def _count(value: Any, where: str) -> int:
    if not isinstance(value, int) or isinstance(value, bool) or value < 0:
        raise _Bad(f"{where}: expected a count (an integer >= 0), got {value!r:.60}")
    return value


def _network(value: Any, where: str) -> dict[str, Any] | None:
    """A step's ``network`` member (the unreliable network's trace), or ``None``."""
    if value is None:
        return None
    where += " network"
    if not isinstance(value, dict):
        raise _Bad(f"{where}: expected an object")
    loads = []
    for load in value.get("loads") or []:
        if not (isinstance(load, list) and len(load) == 4):
            raise _Bad(f"{where} loads: a load is [sender, receiver, sent, lost]")
        sender, receiver, sent, lost = load
        if not (isinstance(sender, str) and isinstance(receiver, str)):
            raise _Bad(f"{where} loads: a load starts with two node names")
        loads.append([sender, receiver, _count(sent, where), _count(lost, where)])
    queues = value.get("queues") or {}
    if not isinstance(queues, dict):
        raise _Bad(f"{where}: 'queues' maps nodes to message counts")
    out: dict[str, Any] = {
        "loads": loads,
        "queues": {str(n): _count(q, where + " queues") for n, q in sorted(queues.items())},
    }
    for kind in ("pictures", "background"):
        counters = value.get(kind) or {}
        if not isinstance(counters, dict):
            raise _Bad(f"{where}: '{kind}' is an object of counters")
        out[kind] = {c: _count(counters.get(c, 0), f"{where} {kind}") for c in _COUNTERS}
    return out


def _blocked(value: Any, where: str) -> list[list[list[int]]]:
    if not isinstance(value, list):
        raise _Bad(f"{where}: 'blocked' is a list of location pairs")
    out = []
    for pair in value:
        if not (isinstance(pair, list) and len(pair) == 2):
            raise _Bad(f"{where}: a blocked pair is [[x, y], [x, y]], got {pair!r:.60}")
        out.append(sorted(_point(p, where + " blocked") for p in pair))
    return sorted(out)


def _events(value: Any, where: str) -> list[dict[str, Any]]:
    if not isinstance(value, list):
        raise _Bad(f"{where}: 'events' is a list")
    out = []
    for ev in value:
        if not isinstance(ev, dict):
            raise _Bad(f"{where}: an event is an object with 'kind'")
        entry = {
            "kind": _need(ev, "kind", str, where + " event"),
            "subjects": _names(ev.get("subjects", []), where + " event subjects"),
        }
        if "place" in ev:
            entry["place"] = _point(ev["place"], where + " event place")
        if "pair" in ev:
            pair = ev["pair"]
            if not (isinstance(pair, list) and len(pair) == 2):
                raise _Bad(f"{where}: an event pair is [[x, y], [x, y]]")
            entry["pair"] = [_point(p, where + " event pair") for p in pair]
        out.append(entry)
    return out


def _agents(value: Any, where: str) -> dict[str, dict[str, Any]]:
    if not isinstance(value, dict):
        raise _Bad(f"{where}: 'agents' maps UAVs to what they did")
    out = {}
    for name, entry in sorted(value.items()):
        w = f"{where} agent {name}"
        if not isinstance(entry, dict):
            raise _Bad(f"{w}: expected an object")
        note = entry.get("note")
        replanned = entry.get("replanned", False)
        if not isinstance(replanned, bool):
            raise _Bad(f"{w}: 'replanned' must be true or false")
        agent: dict[str, Any] = {
            "unexpected": _strings(entry.get("unexpected", []), w + " unexpected"),
            "replanned": replanned,
            "plan": [_point(p, w + " plan") for p in entry.get("plan") or []],
            "note": note if isinstance(note, str) else None,
        }
        # An explanation that is absent (no diagnosis at this step) is not an empty one
        # (a diagnosis that found no event needed): the story tells only the latter.
        if "explanation" in entry:
            agent["explanation"] = _strings(entry["explanation"], w + " explanation")
        if "heard" in entry:
            agent["heard"] = _heard(entry["heard"], w + " heard")
        if isinstance(entry.get("lost_link"), str):
            agent["lost_link"] = entry["lost_link"]
        out[name] = agent
    return out


def _heard(value: Any, where: str) -> list[dict[str, Any]]:
    """The plans an agent heard (plan sharing): ``[{"uav": "u1", "step": 15}]``."""
    if not isinstance(value, list) or not all(
        isinstance(h, dict)
        and isinstance(h.get("uav"), str)
        and isinstance(h.get("step"), int)
        and not isinstance(h.get("step"), bool)
        for h in value
    ):
        raise _Bad(f'{where}: expected a list of {{"uav": NAME, "step": N}}')
    return [{"uav": h["uav"], "step": h["step"]} for h in value]


def _strings(value: Any, where: str) -> list[str]:
    """Like :func:`_names` but keeps the order: observations are listed as the agent gave them."""
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise _Bad(f"{where}: expected a list of strings")
    return list(value)


def _summary(obj: Mapping[str, Any]) -> dict[str, Any]:
    summary = obj["summary"]
    if not isinstance(summary, dict):
        raise _Bad("'summary' is an object")
    return dict(summary)


def parse_trace(text: str, file: str) -> Trace:
    """Read a JSON Lines trace; raises :class:`MissionError` (``E903``) located at the bad line."""
    header: dict[str, Any] | None = None
    steps: list[dict[str, Any]] = []
    lines: list[int] = []
    summary: dict[str, Any] | None = None
    for number, raw in documents.json_lines(text):
        if not raw.strip():
            continue
        try:
            try:
                obj = documents.parse_json(raw)
            except documents.DocumentError as exc:
                raise _Bad(exc.message.replace("not valid JSON", "not JSON"), exc.column) from None
            if summary is not None:
                raise _Bad("nothing may follow the summary line")
            if header is None:
                header = _header(obj)
            elif isinstance(obj, dict) and "summary" in obj:
                summary = _summary(obj)
            elif len(steps) > limits.MAX_HORIZON:
                raise _Bad(f"a trace has at most {limits.MAX_HORIZON + 1} step lines (MAX_HORIZON)")
            else:
                steps.append(_step(obj, len(steps)))
                lines.append(number)
        except _Bad as exc:
            span = Span(file, number, exc.column, number, len(raw) + 1)
            raise MissionError([Diagnostic(BAD_TRACE, str(exc), span)]) from None
    if header is None:
        raise MissionError([Diagnostic(BAD_TRACE, "the trace is empty", Span.point(file))])
    if not steps:
        raise MissionError(
            [Diagnostic(BAD_TRACE, "the trace has no step lines", Span.point(file, 1))]
        )
    return Trace(file, header, tuple(steps), summary, tuple(lines))


def _as_point(p: list[int]) -> Point:
    return (p[0], p[1])


def trace_problems(trace: Trace, mission: Mission) -> list[Diagnostic]:
    """Why ``trace`` cannot be drawn over ``mission`` (``E904``); empty when it can.

    The trace must be of this mission (same name), its fixed objects must stand
    where the mission puts them, and every step must place every UAV of the
    mission; names of radio nodes and targets must be the mission's.
    """
    problems: list[Diagnostic] = []

    def bad(message: str, line: int = 1) -> None:
        if len(problems) < 20:
            problems.append(Diagnostic(TRACE_MISMATCH, message, Span.point(trace.file, line)))

    header = trace.header
    if header["mission"] != mission.name:
        bad(f"the trace is of mission {header['mission']!r}, not {mission.name!r}")
        return problems
    fixed = [header["base"], *header["relays"], *header["targets"]]
    for obj in fixed:
        where = mission.position.get(obj["name"])
        if where is None or where != _as_point(obj["at"]):
            bad(f"{obj['name']} is at {tuple(obj['at'])} in the trace, not in the mission")
    nodes = set(mission.radio_nodes)
    targets = set(mission.targets)
    for step, line in zip(trace.steps, trace.lines, strict=True):
        n = step["step"]
        missing = [u for u in mission.uavs if u not in step["uavs"]]
        if missing:
            bad(f"step {n} does not place {', '.join(missing)}", line)
        unknown = sorted(set(step["uavs"]) - set(mission.uavs))
        named = set(step["down"]) | set(step["holders"]) | {x for p in step["links"] for x in p}
        unknown += sorted(named - nodes)
        if unknown:
            bad(f"step {n} names radio nodes that the mission does not have: {unknown}", line)
        pictures = {t for ts in step["holders"].values() for t in ts} | set(step["base_pictures"])
        pictures |= {t for u in step["uavs"].values() for t in u["pictures"]}
        strange = sorted(pictures - targets)
        if strange:
            bad(f"step {n} names targets that the mission does not have: {strange}", line)
    return problems
