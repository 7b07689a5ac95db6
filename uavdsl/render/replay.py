"""The HTML replay: one self-contained page that steps through a simulation trace.

The page is built from package data (``replay.html``, ``replay.css``,
``replay.js``) with the static map from :func:`uavdsl.render.mapview.draw_map`
inline and the trace embedded as JSON in ``<script type="application/json">``.
Nothing is loaded from anywhere else: no external scripts, styles, fonts or
images, no network access, so the file can be mailed, archived or opened from
a CI artifact. Python computes every pixel position the page needs (the fixed
nodes and each UAV's marker at each step, fan-out included); the page's
script only draws them.
"""

from __future__ import annotations

import json
import re
from html import escape
from importlib import resources
from typing import Any

from uavdsl.model import Mission, Point
from uavdsl.render.layout import fan_out, uav_colour
from uavdsl.render.mapview import MapStyle, draw_map, drawn_objects
from uavdsl.render.trace import Trace
from uavdsl.runtime.story import story

__all__ = ["render_replay", "embed_json"]


def _asset(name: str) -> str:
    return resources.files("uavdsl.render").joinpath(name).read_text(encoding="utf-8")


def embed_json(value: Any) -> str:
    """JSON that is safe inside a ``<script>`` element: no ``<``, ``>`` or ``&`` left as is."""
    text = json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def _rounded(p: tuple[float, float]) -> list[float]:
    return [round(p[0], 2), round(p[1], 2)]


def _layout(mission: Mission, trace: Trace, style: MapStyle | None) -> tuple[str, dict[str, Any]]:
    plan = {u: [(p[0], p[1]) for p in path] for u, path in trace.header["plan"].items()}
    drawing = draw_map(mission, style=style, replay_paths=plan)
    vp = drawing.viewport
    frames = []
    seen: set[Point] = set()
    occupied = drawn_objects(mission)
    for record in trace.steps:
        at = {u: (e["at"][0], e["at"][1]) for u, e in record["uavs"].items()}
        seen.update(at.values())
        offsets = fan_out(at, mission.uavs, drawing.marker_radius * 1.3, occupied)
        frame = {}
        for u in mission.uavs:
            x, y = vp.px(at[u])
            frame[u] = _rounded((x + offsets[u][0], y + offsets[u][1]))
        frames.append(frame)
    for record in trace.steps:
        for entry in record["agents"].values():
            seen.update((p[0], p[1]) for p in entry["plan"])
    labels = {f"{p[0]},{p[1]}": mission.place_label(p) for p in sorted(seen)}
    layout = {
        "viewport": vp.to_dict(),
        "marker": drawing.marker_radius,
        "symbol": max(3.5, min(7.0, vp.scale * 0.28)),
        "nodes": {n: _rounded(vp.px(mission.position[n])) for n in (mission.base, *mission.relays)},
        "uavs": list(mission.uavs),
        "targets": list(mission.targets),
        "colours": {u: uav_colour(i) for i, u in enumerate(mission.uavs)},
        "labels": labels,
        "frames": frames,
    }
    return drawing.svg, layout


def _meta(mission: Mission, trace: Trace) -> str:
    header = trace.header
    parts = [f"{len(trace.steps)} steps"]
    if header.get("strategy"):
        parts.insert(0, f"plan strategy {header['strategy']}")
    if header.get("seed") is not None:
        parts.append(f"seed {header['seed']}")
    parts.append(f"radio range {mission.radio_range}, move range {mission.move_range}")
    summary = trace.summary
    if summary is None:
        parts.append("no summary (simulation interrupted)")
    elif summary.get("success"):
        parts.append(
            f"success: length {summary.get('length')}, staleness {summary.get('staleness')}"
        )
    else:
        parts.append("the mission failed")
    return " \u00b7 ".join(parts)


def _story(mission: Mission, trace: Trace) -> list[dict[str, Any]]:
    """The log's lines: the story ``uavdsl simulate`` tells, in the same words."""
    plan = {u: [(p[0], p[1]) for p in path] for u, path in trace.header["plan"].items()}
    return [line.to_dict() for line in story(mission, plan, trace.steps)]


def render_replay(mission: Mission, trace: Trace, *, style: MapStyle | None = None) -> str:
    """The replay page for ``trace`` over ``mission``; check them with ``trace_problems`` first.

    Same inputs, same bytes: the page has no timestamps and its JSON keys are sorted.
    """
    svg, layout = _layout(mission, trace, style)
    heading = f"mission {mission.name}: replay"
    parts = {
        "TITLE": escape(f"{mission.name} replay (uavdsl)"),
        "HEADING": escape(heading),
        "META": escape(_meta(mission, trace)),
        "STEPS": str(len(trace.steps)),
        "LAST": str(len(trace.steps) - 1),
        "CSS": _asset("replay.css").rstrip("\n"),
        "MAP": svg.rstrip("\n"),
        "DATA": embed_json(
            {"trace": trace.to_dict(), "layout": layout, "story": _story(mission, trace)}
        ),
        "JS": _asset("replay.js").rstrip("\n"),
    }
    # One pass over the template, so text inside the inserted parts is never substituted.
    return re.sub(r"@@([A-Z]+)@@", lambda m: parts[m.group(1)], _asset("replay.html"))
