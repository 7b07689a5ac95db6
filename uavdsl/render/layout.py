"""From grid coordinates to pixels: the map's scale, axis ticks, UAV colours and fan-out.

The grid of the paper has its origin in the lower-left corner and the y axis
pointing up, while SVG's y axis points down; :class:`Viewport` is the one
place where that flip happens. The map, the snapshot and the HTML replay all
place things through the same viewport, so they line up exactly.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass

from uavdsl.model import Point

__all__ = [
    "UAV_COLOURS",
    "Viewport",
    "fit_viewport",
    "nice_ticks",
    "uav_colour",
    "fan_out",
    "compress_steps",
]

UAV_COLOURS: tuple[str, ...] = (
    "#1f77b4",
    "#9467bd",
    "#2ca02c",
    "#e377c2",
    "#17becf",
    "#8c564b",
    "#bcbd22",
    "#7f7f7f",
)
"""Distinct colours for UAVs, in declaration order (then repeating); none is a symbol colour."""


def uav_colour(index: int) -> str:
    return UAV_COLOURS[index % len(UAV_COLOURS)]


@dataclass(frozen=True)
class Viewport:
    """A window ``[min_x, max_x] x [min_y, max_y]`` of the grid drawn at ``scale`` pixels per unit.

    ``left`` and ``top`` are the pixel position of the window's upper-left
    corner (``(min_x, max_y)`` in grid terms) inside the picture.
    """

    min_x: float
    min_y: float
    max_x: float
    max_y: float
    scale: float
    left: float
    top: float

    @property
    def width(self) -> float:
        return (self.max_x - self.min_x) * self.scale

    @property
    def height(self) -> float:
        return (self.max_y - self.min_y) * self.scale

    def px(self, p: tuple[float, float]) -> tuple[float, float]:
        """Pixel position of grid point ``p`` (y up in the grid, down on screen)."""
        return (
            self.left + (p[0] - self.min_x) * self.scale,
            self.top + (self.max_y - p[1]) * self.scale,
        )

    def to_dict(self) -> dict[str, float]:
        """The numbers the replay's script needs to place things exactly like Python does."""
        return {
            "min_x": self.min_x,
            "min_y": self.min_y,
            "max_x": self.max_x,
            "max_y": self.max_y,
            "scale": self.scale,
            "left": self.left,
            "top": self.top,
        }


def fit_viewport(
    pts: Iterable[Point],
    *,
    max_size: float,
    margin_units: float,
    left: float,
    top: float,
    max_scale: float = 40.0,
) -> Viewport:
    """The smallest window around ``pts`` plus a margin, scaled so its longer side fits.

    The scale is a round number of pixels per unit when it is at least 1, so
    the same mission always gives the same picture and grid lines fall on
    whole pixels. A single point (or none) still gets a window of one unit.
    """
    pts = list(pts) or [(0, 0)]
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    min_x, max_x = min(xs) - margin_units, max(xs) + margin_units
    min_y, max_y = min(ys) - margin_units, max(ys) + margin_units
    extent = max(max_x - min_x, max_y - min_y, 1.0)
    scale = min(max_size / extent, max_scale)
    scale = math.floor(scale) if scale >= 1 else scale
    return Viewport(min_x, min_y, max_x, max_y, scale, left, top)


def nice_ticks(low: float, high: float, target: int = 8) -> tuple[int, ...]:
    """Integer tick positions in ``[low, high]``, spaced 1, 2 or 5 times a power of ten."""
    span = max(high - low, 1.0)
    raw = span / max(target, 1)
    power = 10 ** math.floor(math.log10(raw)) if raw >= 1 else 1
    step = next(m * power for m in (1, 2, 5, 10) if m * power >= raw)
    step = max(int(step), 1)
    first = math.ceil(low / step) * step
    return tuple(range(int(first), int(math.floor(high)) + 1, step))


def fan_out(
    at: Mapping[str, Point],
    order: Sequence[str],
    radius: float,
    occupied: Collection[Point] = (),
) -> dict[str, tuple[float, float]]:
    """Pixel offsets that spread UAVs sharing a location around it, so each stays visible.

    ``k`` UAVs at one place sit evenly on a circle of ``radius`` pixels, in
    ``order`` (declaration order), the first one up-left. A UAV alone gets no
    offset, unless its location is ``occupied`` by a drawn object (the base, a
    relay, a target), which it would hide: then it moves up-left.
    """
    groups: dict[Point, list[str]] = {}
    for name in order:
        if name in at:
            groups.setdefault(at[name], []).append(name)
    offsets: dict[str, tuple[float, float]] = {}
    for names in groups.values():
        if len(names) == 1 and at[names[0]] not in occupied:
            offsets[names[0]] = (0.0, 0.0)
            continue
        for k, name in enumerate(names):
            angle = math.pi * 0.75 + 2 * math.pi * k / len(names)
            offsets[name] = (
                round(radius * math.cos(angle), 2),
                round(-radius * math.sin(angle), 2),
            )
    return offsets


def compress_steps(steps: Sequence[int]) -> str:
    """``[0, 1, 2, 7]`` -> ``"0-2,7"``: the step numbers shown next to a path vertex."""
    parts: list[str] = []
    run_start = prev = None
    for s in sorted(set(steps)):
        if prev is not None and s == prev + 1:
            prev = s
            continue
        if run_start is not None:
            parts.append(str(run_start) if run_start == prev else f"{run_start}-{prev}")
        run_start = prev = s
    if run_start is not None:
        parts.append(str(run_start) if run_start == prev else f"{run_start}-{prev}")
    return ",".join(parts)
