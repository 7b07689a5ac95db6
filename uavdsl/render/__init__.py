"""Pictures of missions: SVG/PNG maps, plan paths, step snapshots and the HTML replay.

Pure functions from plain data (a :class:`~uavdsl.model.Mission`, a
:class:`~uavdsl.plan.Plan`, a parsed simulation trace) to SVG text, PNG bytes
or HTML text; nothing here prints or writes files. ``uavdsl render`` in
:mod:`uavdsl.cli.render` is the shell around it.
"""

from __future__ import annotations

from uavdsl.render.inputs import InputError, plan_problems, read_plan, read_trace
from uavdsl.render.mapview import MapDrawing, MapStyle, draw_map, render_map
from uavdsl.render.png import PngBackendUnavailable, available_png_backends, svg_to_png
from uavdsl.render.replay import render_replay
from uavdsl.render.snapshot import Snapshot, snapshot_from_plan, snapshot_from_trace
from uavdsl.render.trace import Trace, parse_trace, trace_problems

__all__ = [
    "InputError",
    "MapDrawing",
    "MapStyle",
    "PngBackendUnavailable",
    "Snapshot",
    "Trace",
    "available_png_backends",
    "draw_map",
    "parse_trace",
    "plan_problems",
    "read_plan",
    "read_trace",
    "render_map",
    "render_replay",
    "snapshot_from_plan",
    "snapshot_from_trace",
    "svg_to_png",
    "trace_problems",
]
