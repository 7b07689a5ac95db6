"""The mission map as SVG: locations, neighbour pairs, radio ranges, objects, plan paths, snapshots.

One drawing function, :func:`draw_map`, serves the three pictures of
``uavdsl render``: the plain mission map, the map with each UAV's planned
path, and the snapshot of one step (UAV positions, nodes down, radio links up,
pictures held). The HTML replay reuses it for its static background and
places its moving parts through the returned :class:`Viewport`.

Readability for big missions: the whole drawing is scaled to fit a fixed size,
symbols shrink with the scale down to a minimum, neighbour pairs are one
light path (left out, with a note in the legend, beyond
``MapStyle.max_neighbour_pairs``), and object labels are capped at
``MapStyle.max_labels`` (base first, then targets, relays, named waypoints).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from uavdsl.model import Mission, Point
from uavdsl.plan import Plan
from uavdsl.render.layout import (
    Viewport,
    compress_steps,
    fan_out,
    fit_viewport,
    nice_ticks,
    uav_colour,
)
from uavdsl.render.snapshot import Snapshot
from uavdsl.render.svg import SVG_NS, SvgWriter, num, points
from uavdsl.world.contact import linked_pairs

__all__ = [
    "MapStyle",
    "MapDrawing",
    "draw_map",
    "render_map",
    "fixed_radio_links",
    "drawn_objects",
]

FONT = "DejaVu Sans, Verdana, Arial, sans-serif"
PAD = 16
AXIS_LEFT = 40
AXIS_BOTTOM = 26
LEGEND_GAP = 28
LEGEND_WIDTH = 210
LEGEND_ROW = 19

BASE_COLOUR = "#222222"
RELAY_COLOUR = "#e08a00"
TARGET_COLOUR = "#d62728"
RANGE_COLOUR = "#1f77b4"
RADIO_LINK_COLOUR = "#3a7dc9"
LINK_PAIR_COLOUR = "#2ca02c"
NOFLY_COLOUR = "#c00000"
DOWN_COLOUR = "#9a9a9a"
HOLDING_COLOUR = "#116611"


@dataclass(frozen=True)
class MapStyle:
    """Knobs of the drawing; the defaults are what ``uavdsl render`` uses."""

    max_size: int = 720
    """Pixels of the longer side of the plot area."""
    max_labels: int = 60
    """Object labels drawn at most (UAV labels are always drawn)."""
    max_neighbour_pairs: int = 20_000
    """Beyond this many neighbour pairs they are not drawn (the legend says so)."""


@dataclass(frozen=True)
class MapDrawing:
    """An SVG document and the viewport it was drawn with (pixels of every grid point)."""

    svg: str
    viewport: Viewport
    width: int
    height: int
    marker_radius: float
    """Radius of a UAV marker, also the fan-out radius the replay uses."""


def fixed_radio_links(mission: Mission) -> tuple[tuple[str, str], ...]:
    """Radio links between the fixed nodes (base and relays), all up: the static network."""
    return linked_pairs(mission, {}, up=frozenset((mission.base, *mission.relays)))


def drawn_objects(mission: Mission) -> frozenset[Point]:
    """Locations with a symbol (base, relay, target) that a UAV marker should not hide."""
    m = mission
    return frozenset(m.position[n] for n in (m.base, *m.relays, *m.targets))


def _clamp(value: float, low: float, high: float) -> float:
    return max(low, min(high, value))


class _Map:
    """The drawing state shared by the layer methods: writer, viewport, sizes."""

    def __init__(self, mission: Mission, vp: Viewport, style: MapStyle) -> None:
        self.mission = mission
        self.vp = vp
        self.style = style
        self.w = SvgWriter()
        self.symbol = _clamp(vp.scale * 0.28, 3.5, 7.0)
        self.dot = _clamp(vp.scale * 0.07, 0.9, 2.2)
        self.marker = _clamp(vp.scale * 0.22, 4.0, 7.0)
        self.font = 11 if vp.scale >= 6 else 9
        self.occupied = drawn_objects(mission)

    def px(self, p: tuple[float, float]) -> tuple[float, float]:
        return self.vp.px(p)

    # -- background and axes -------------------------------------------------------------

    def axes(self) -> None:
        vp, w = self.vp, self.w
        right, bottom = vp.left + vp.width, vp.top + vp.height
        w.element(
            "rect",
            class_="plot",
            x=vp.left,
            y=vp.top,
            width=vp.width,
            height=vp.height,
            fill="#fcfcfc",
            stroke="#999999",
            stroke_width=0.8,
        )
        w.open("g", class_="grid", stroke="#f0f0f0", stroke_width=0.6)
        # A geo-referenced mission is labelled in metres from the origin (ticks
        # at round metre values); any other in grid units.
        geo = self.mission.geo
        unit = geo.cell if geo is not None else 1.0
        xs = nice_ticks(vp.min_x * unit, vp.max_x * unit)
        ys = nice_ticks(vp.min_y * unit, vp.max_y * unit)
        for x in xs:
            px = vp.px((x / unit, 0))[0]
            w.element("line", x1=px, y1=vp.top, x2=px, y2=bottom)
        for y in ys:
            py = vp.px((0, y / unit))[1]
            w.element("line", x1=vp.left, y1=py, x2=right, y2=py)
        w.close("g")
        w.open("g", class_="ticks", font_size=9, fill="#666666", font_family=FONT)
        for x in xs:
            at = vp.px((x / unit, 0))[0]
            w.element("text", str(x), x=at, y=bottom + 13, text_anchor="middle")
        for y in ys:
            at = vp.px((0, y / unit))[1] + 3
            w.element("text", str(y), x=vp.left - 5, y=at, text_anchor="end")
        if geo is not None:
            middle = vp.top + vp.height / 2
            w.element(
                "text",
                "metres east of the origin",
                class_="axis-unit",
                x=vp.left + vp.width / 2,
                y=bottom + 24,
                text_anchor="middle",
            )
            w.element(
                "text",
                "metres north",
                class_="axis-unit",
                x=vp.left - 32,
                y=middle,
                text_anchor="middle",
                transform=f"rotate(-90 {vp.left - 32:g} {middle:g})",
            )
        w.close("g")

    # -- the static mission ------------------------------------------------------------

    def ranges(self, down: frozenset[str]) -> None:
        m, w = self.mission, self.w
        nodes = (m.base, *m.relays)
        few = len(nodes) <= 20
        opacity, edge = (0.045, 0.55) if few else (0.02, 0.25)
        w.open("g", class_="ranges", clip_path="url(#plot-clip)")
        for n in nodes:
            colour = DOWN_COLOUR if n in down else RANGE_COLOUR
            x, y = self.px(m.position[n])
            w.element(
                "circle",
                class_="range down" if n in down else "range",
                data_node=n,
                cx=x,
                cy=y,
                r=m.radio_range * self.vp.scale,
                fill=colour,
                fill_opacity=opacity,
                stroke=colour,
                stroke_opacity=edge,
                stroke_width=1,
                stroke_dasharray="5 4",
            )
        w.close("g")

    def neighbours(self) -> int:
        """One light path for all neighbour pairs; returns how many pairs there are."""
        m = self.mission
        pairs = [(p, q) for p, ns in m.neighbours.items() for q in ns if p < q]
        if not pairs or len(pairs) > self.style.max_neighbour_pairs:
            return len(pairs)
        parts = []
        for p, q in pairs:
            (x1, y1), (x2, y2) = self.px(p), self.px(q)
            parts.append(f"M{num(x1)} {num(y1)}L{num(x2)} {num(y2)}")
        width = 0.7 if len(pairs) <= 2000 else 0.4
        self.w.element(
            "path",
            class_="neighbours",
            d="".join(parts),
            fill="none",
            stroke="#b4b4b4",
            stroke_width=width,
        )
        return len(pairs)

    def special_pairs(self) -> None:
        m, w = self.mission, self.w
        for a, b in sorted(m.links):
            (x1, y1), (x2, y2) = self.px(a), self.px(b)
            w.element(
                "line",
                class_="link-pair",
                x1=x1,
                y1=y1,
                x2=x2,
                y2=y2,
                stroke=LINK_PAIR_COLOUR,
                stroke_width=2.2,
                stroke_linecap="round",
            )
        for a, b in sorted(m.nofly):
            (x1, y1), (x2, y2) = self.px(a), self.px(b)
            w.open("g", class_="nofly")
            w.element(
                "line",
                x1=x1,
                y1=y1,
                x2=x2,
                y2=y2,
                stroke=NOFLY_COLOUR,
                stroke_width=1.6,
                stroke_dasharray="3 3",
            )
            self.cross((x1 + x2) / 2, (y1 + y2) / 2, 3.5, NOFLY_COLOUR, 1.6)
            w.close("g")

    def radio_links(
        self, links: Sequence[tuple[str, str]], where: Mapping[str, tuple[float, float]]
    ) -> None:
        w = self.w
        w.open("g", class_="radio-links", stroke=RADIO_LINK_COLOUR, stroke_width=1.3)
        for a, b in links:
            (x1, y1), (x2, y2) = where[a], where[b]
            w.element("line", class_="radio-link", data_link=f"{a} {b}", x1=x1, y1=y1, x2=x2, y2=y2)
        w.close("g")

    def locations(self) -> None:
        w = self.w
        w.open("g", class_="locations", fill="#8a8a8a")
        for p in self.mission.locations:
            x, y = self.px(p)
            w.element("circle", class_="loc", cx=x, cy=y, r=self.dot)
        w.close("g")

    def cross(self, x: float, y: float, r: float, colour: str, width: float) -> None:
        self.w.element(
            "path",
            class_="cross",
            d=f"M{num(x - r)} {num(y - r)}L{num(x + r)} {num(y + r)}"
            f"M{num(x - r)} {num(y + r)}L{num(x + r)} {num(y - r)}",
            stroke=colour,
            stroke_width=width,
            fill="none",
        )

    def objects(self, down: frozenset[str]) -> None:
        m, w, s = self.mission, self.w, self.symbol
        w.open("g", class_="objects", stroke="#ffffff", stroke_width=1)
        for n in m.waypoints:
            x, y = self.px(m.position[n])
            w.element(
                "circle",
                class_="waypoint",
                data_node=n,
                cx=x,
                cy=y,
                r=s * 0.6,
                fill="none",
                stroke="#555555",
            )
        for n in m.targets:
            x, y = self.px(m.position[n])
            w.element(
                "polygon",
                class_="target",
                data_node=n,
                fill=TARGET_COLOUR,
                points=points(_star(x, y, s * 1.25)),
            )
        for n in m.relays:
            x, y = self.px(m.position[n])
            tri = ((x, y - s * 1.1), (x + s, y + s * 0.75), (x - s, y + s * 0.75))
            w.element(
                "polygon",
                class_="relay down" if n in down else "relay",
                data_node=n,
                fill=DOWN_COLOUR if n in down else RELAY_COLOUR,
                points=points(tri),
            )
        x, y = self.px(m.position[m.base])
        w.element(
            "rect",
            class_="base down" if m.base in down else "base",
            data_node=m.base,
            x=x - s,
            y=y - s,
            width=2 * s,
            height=2 * s,
            fill=DOWN_COLOUR if m.base in down else BASE_COLOUR,
        )
        w.close("g")
        if down:
            w.open("g", class_="down-marks")
            for n in (m.base, *m.relays):
                if n in down:
                    x, y = self.px(m.position[n])
                    self.cross(x, y, s * 1.2, NOFLY_COLOUR, 2)
            w.close("g")

    def labels(self) -> None:
        m, w = self.mission, self.w
        wanted = [m.base, *m.targets, *m.relays, *m.waypoints][: self.style.max_labels]
        w.open("g", class_="labels", font_size=self.font, font_family=FONT, fill="#333333")
        for n in wanted:
            x, y = self.px(m.position[n])
            w.element("text", n, class_="label", x=x + self.symbol + 2, y=y - self.symbol + 1)
        w.close("g")

    # -- UAVs: paths, markers, pictures -------------------------------------------------

    def paths(self, paths: Mapping[str, Sequence[Point]], *, faint: bool) -> None:
        """Each UAV's path, offset per UAV so that shared segments stay visible."""
        m, w = self.mission, self.w
        order = [u for u in m.uavs if u in paths]
        w.open("g", class_="plan-paths faint" if faint else "plan-paths", fill="none")
        for k, u in enumerate(order):
            d = (k - (len(order) - 1) / 2) * 3.0
            pix = [(x + d, y + d) for x, y in (self.px(p) for p in paths[u])]
            colour = uav_colour(m.uavs.index(u))
            w.element(
                "polyline",
                class_="path",
                data_uav=u,
                points=points(pix),
                stroke=colour,
                stroke_width=1.6 if faint else 2.6,
                stroke_opacity=0.45 if faint else 0.85,
                stroke_dasharray="6 4" if faint else None,
                stroke_linejoin="round",
                stroke_linecap="round",
            )
        w.close("g")
        if faint:
            return
        w.open("g", class_="step-numbers", font_size=9, font_family=FONT)
        for k, u in enumerate(order):
            colour = uav_colour(m.uavs.index(u))
            seen: dict[Point, list[int]] = {}
            for step, p in enumerate(paths[u]):
                seen.setdefault(p, []).append(step)
            for p, steps in seen.items():
                x, y = self.px(p)
                w.element(
                    "text",
                    compress_steps(steps),
                    class_="step-num",
                    data_uav=u,
                    x=x + 5,
                    y=y + 12 + 10 * k,
                    fill=colour,
                )
        w.close("g")

    def uav_pixels(self, at: Mapping[str, Point]) -> dict[str, tuple[float, float]]:
        """Marker pixels of each UAV, fanned out where several share a location."""
        offsets = fan_out(at, self.mission.uavs, self.marker * 1.3, self.occupied)
        where = {}
        for u in self.mission.uavs:
            if u in at:
                x, y = self.px(at[u])
                where[u] = (x + offsets[u][0], y + offsets[u][1])
        return where

    def uav_markers(
        self, at: Mapping[str, Point], status: Mapping[str, str], down: frozenset[str], cls: str
    ) -> None:
        """A marker per UAV: filled when active, hollow when aborted, grey when lost."""
        m, w, r = self.mission, self.w, self.marker
        where = self.uav_pixels(at)
        w.open("g", class_="uavs", font_size=self.font, font_family=FONT)
        for i, u in enumerate(m.uavs):
            if u not in where:
                continue
            x, y = where[u]
            colour = uav_colour(i)
            state = status.get(u, "active")
            hollow = state == "aborted"
            fill = DOWN_COLOUR if state == "lost" else ("#ffffff" if hollow else colour)
            w.open("g", class_=cls, data_uav=u, data_status=state)
            w.element(
                "circle",
                cx=x,
                cy=y,
                r=r,
                fill=fill,
                stroke=colour if hollow else "#ffffff",
                stroke_width=2 if hollow else 1.5,
            )
            if u in down:
                self.cross(x, y, r * 0.9, NOFLY_COLOUR, 1.8)
            # Labels go on the side the fan-out pushed the marker to (left when alone),
            # away from object labels (upper right) and pictures (lower right).
            right = x > self.px(at[u])[0]
            w.element(
                "text",
                u,
                x=x + r + 2 if right else x - r - 2,
                y=y + 4,
                fill=colour,
                font_weight="bold",
                text_anchor="start" if right else "end",
            )
            w.close("g")
        w.close("g")

    def holdings(self, snap: Snapshot, where: Mapping[str, tuple[float, float]]) -> None:
        w = self.w
        w.open("g", class_="holdings", font_size=9, font_family=FONT, fill=HOLDING_COLOUR)
        for node, targets in sorted(snap.holders.items()):
            if node not in where or not targets:
                continue
            x, y = where[node]
            w.element(
                "text",
                " ".join(targets),
                class_="holding",
                data_node=node,
                x=x + self.symbol + 2,
                y=y + self.symbol + 9,
            )
        w.close("g")


def _star(x: float, y: float, r: float) -> list[tuple[float, float]]:
    pts = []
    for k in range(10):
        radius = r if k % 2 == 0 else r * 0.45
        angle = math.pi / 2 + k * math.pi / 5
        pts.append((x + radius * math.cos(angle), y - radius * math.sin(angle)))
    return pts


def _title_lines(
    mission: Mission, plan: Plan | None, snap: Snapshot | None
) -> list[tuple[str, str]]:
    """(class, text) of each title line."""
    m = mission
    lines = [("title", f"mission {m.name}")]
    if m.description:
        lines.append(("description", m.description))
    lines.append(
        (
            "ranges",
            f"radio range {m.radio_range} · move range {m.move_range} · sensing range "
            f"{m.sensing_range} · horizon {m.horizon} · {len(m.locations)} locations",
        )
    )
    if m.geo is not None:
        g = m.geo
        lat = f"{abs(g.latitude):.6f}°{'N' if g.latitude >= 0 else 'S'}"
        lon = f"{abs(g.longitude):.6f}°{'E' if g.longitude >= 0 else 'W'}"
        lines.append(
            (
                "geo",
                f"origin (0, 0) at {lat} {lon} (WGS84) · cell {g.cell:g} m · altitude "
                f"{g.altitude:g} m · step {g.step_duration:g} s",
            )
        )
    if plan is not None:
        met = plan.metrics
        result = (
            f"length {met.length}, staleness {met.staleness}" if met.success else "mission fails"
        )
        proof = "optimal" if plan.optimal else "not proven optimal"
        lines.append(("plan", f"plan: {plan.strategy} strategy, {result} ({proof})"))
    if snap is not None:
        got = ", ".join(snap.base_pictures) or "none"
        lines.append(
            (
                "snapshot",
                f"step {snap.step} ({snap.source}): base has {got} "
                f"({len(snap.base_pictures)} of {len(m.targets)})",
            )
        )
    return lines


def _legend(
    d: _Map,
    x0: float,
    y0: float,
    *,
    pairs: int,
    snap: Snapshot | None,
    paths: Mapping[str, Sequence[Point]] | None,
    replay: bool,
) -> float:
    """Draws the legend from ``(x0, y0)``; returns the y below its last row."""
    m, w, s = d.mission, d.w, 5.0
    w.open("g", class_="legend", font_size=11, font_family=FONT, fill="#333333")
    w.element("text", "legend", x=x0, y=y0, font_weight="bold")
    y = y0 + LEGEND_ROW
    cx = x0 + 8

    def row(text: str) -> None:
        nonlocal y
        w.element("text", text, class_="legend-entry", x=x0 + 22, y=y + 4)
        y += LEGEND_ROW

    w.element("rect", x=cx - s, y=y - s, width=2 * s, height=2 * s, fill=BASE_COLOUR)
    row(f"base {m.base}")
    if m.relays:
        tri = ((cx, y - s * 1.1), (cx + s, y + s * 0.75), (cx - s, y + s * 0.75))
        w.element("polygon", points=points(tri), fill=RELAY_COLOUR)
        row(f"relay ({len(m.relays)})")
    w.element("polygon", points=points(_star(cx, y, s * 1.25)), fill=TARGET_COLOUR)
    row(f"target ({len(m.targets)})")
    if m.waypoints:
        w.element("circle", cx=cx, cy=y, r=s * 0.6, fill="none", stroke="#555555")
        row(f"named waypoint ({len(m.waypoints)})")
    w.element("circle", cx=cx, cy=y, r=2, fill="#8a8a8a")
    row(f"location ({len(m.locations)})")
    if pairs > d.style.max_neighbour_pairs:
        row(f"neighbour pairs: {pairs}, not drawn")
    elif pairs:
        w.element("line", x1=cx - 7, y1=y, x2=cx + 7, y2=y, stroke="#b4b4b4", stroke_width=1)
        row(f"neighbour pair ({pairs})")
    if m.links:
        w.element(
            "line", x1=cx - 7, y1=y, x2=cx + 7, y2=y, stroke=LINK_PAIR_COLOUR, stroke_width=2.2
        )
        row(f"link pair ({len(m.links)})")
    if m.nofly:
        w.element(
            "line",
            x1=cx - 7,
            y1=y,
            x2=cx + 7,
            y2=y,
            stroke=NOFLY_COLOUR,
            stroke_width=1.6,
            stroke_dasharray="3 3",
        )
        row(f"no-fly pair ({len(m.nofly)})")
    w.element(
        "circle",
        cx=cx,
        cy=y,
        r=6,
        fill=RANGE_COLOUR,
        fill_opacity=0.1,
        stroke=RANGE_COLOUR,
        stroke_opacity=0.6,
        stroke_dasharray="3 2",
    )
    row(f"radio range {m.radio_range}")
    w.element("line", x1=cx - 7, y1=y, x2=cx + 7, y2=y, stroke=RADIO_LINK_COLOUR, stroke_width=1.3)
    row("radio link up" if snap is not None or replay else "radio link (fixed nodes)")
    if (snap is not None and snap.down) or replay:
        d.cross(cx, y, 5, NOFLY_COLOUR, 2)
        row("radio node down")
    if (snap is not None and snap.holders) or replay:
        w.element("text", "t1", x=cx - 6, y=y + 4, fill=HOLDING_COLOUR, font_size=9)
        row("pictures held")
    for i, u in enumerate(m.uavs):
        colour = uav_colour(i)
        w.element("circle", cx=cx, cy=y, r=5, fill=colour, stroke="#ffffff")
        if snap is not None and u in snap.uavs:
            at = snap.uavs[u]
            row(f"{u} at {m.place_label(at)}, {snap.status.get(u, 'active')}")
        elif paths is not None and u in paths:
            row(f"{u}: {'planned ' if replay else ''}path, {len(paths[u]) - 1} steps")
        else:
            row(f"{u} starts at {m.place_label(m.position[u])}")
    w.close("g")
    return y


def draw_map(
    mission: Mission,
    *,
    plan: Plan | None = None,
    snapshot: Snapshot | None = None,
    style: MapStyle | None = None,
    replay_paths: Mapping[str, Sequence[Point]] | None = None,
) -> MapDrawing:
    """Draw the mission (with ``plan``'s paths and/or the ``snapshot`` at one step).

    ``replay_paths`` makes the background of the HTML replay instead: the
    paths drawn faint and unnumbered, no UAV markers and no static radio links
    (the page draws both per step), an empty ``<g id="dynamic">`` layer on top
    and no XML namespace declaration (the SVG is inline in HTML).
    """
    style = style or MapStyle()
    m = mission
    replay = replay_paths is not None
    paths: Mapping[str, Sequence[Point]] | None = (
        replay_paths if replay else (plan.paths if plan is not None else None)
    )
    extra: list[Point] = [p for path in (paths or {}).values() for p in path]
    if snapshot is not None:
        extra.extend(snapshot.uavs.values())
    everything = [*m.locations, *m.position.values(), *extra]
    xs = [p[0] for p in everything] or [0]
    ys = [p[1] for p in everything] or [0]
    extent = max(max(xs) - min(xs), max(ys) - min(ys), 1)
    titles = _title_lines(m, plan, snapshot)
    title_height = 22 + 16 * (len(titles) - 1)
    vp = fit_viewport(
        everything,
        max_size=style.max_size,
        margin_units=max(1.0, round(extent * 0.06, 2)),
        left=PAD + AXIS_LEFT,
        top=PAD + title_height + 10,
    )
    d = _Map(m, vp, style)
    down = snapshot.down if snapshot is not None else frozenset()

    body = SvgWriter()
    d.w = body
    d.ranges(down)
    pairs = d.neighbours()
    d.special_pairs()
    fixed_px = {n: vp.px(m.position[n]) for n in (m.base, *m.relays)}
    if snapshot is None and not replay:
        d.radio_links(fixed_radio_links(m), fixed_px)
    d.locations()
    if paths is not None:
        d.paths(paths, faint=replay or snapshot is not None)
    d.objects(down)
    d.labels()
    if snapshot is not None:
        link_px = {**fixed_px, **d.uav_pixels(snapshot.uavs)}
        d.radio_links(snapshot.links, link_px)
        d.uav_markers(snapshot.uavs, snapshot.status, down, "uav")
        d.holdings(snapshot, link_px)
    elif not replay:
        d.uav_markers({u: m.position[u] for u in m.uavs}, {}, frozenset(), "uav-start")
    if replay:
        body.element("g", "", id="dynamic")

    legend_x = vp.left + vp.width + LEGEND_GAP
    d.w = legend = SvgWriter()
    legend_bottom = _legend(
        d, legend_x, vp.top + 10, pairs=pairs, snap=snapshot, paths=paths, replay=replay
    )

    width = math.ceil(legend_x + LEGEND_WIDTH + PAD)
    height = math.ceil(max(vp.top + vp.height + AXIS_BOTTOM + PAD, legend_bottom + PAD))
    d.w = out = SvgWriter()
    out.open(
        "svg",
        xmlns=None if replay else SVG_NS,
        id="map" if replay else None,
        width=width,
        height=height,
        viewBox=f"0 0 {width} {height}",
        font_family=FONT,
    )
    out.element("title", f"mission {m.name}")
    out.open("defs")
    out.open("clipPath", id="plot-clip")
    out.element("rect", x=vp.left, y=vp.top, width=vp.width, height=vp.height)
    out.close("clipPath")
    out.close("defs")
    out.element("rect", class_="background", x=0, y=0, width=width, height=height, fill="#ffffff")
    out.open("g", class_="title", fill="#222222")
    y = PAD + 14
    for cls, text in titles:
        big = cls == "title"
        out.element(
            "text",
            text,
            class_=cls,
            x=PAD,
            y=y,
            font_size=16 if big else 12,
            font_weight="bold" if big else None,
            font_style="italic" if cls == "description" else None,
        )
        y += 22 if big else 16
    out.close("g")
    d.axes()
    out.open("g", class_="map")
    out.extend(body)
    out.close("g")
    out.extend(legend)
    out.close("svg")
    svg = out.text()
    if not replay:
        svg = '<?xml version="1.0" encoding="UTF-8"?>\n' + svg
    return MapDrawing(svg, vp, width, height, d.marker)


def render_map(
    mission: Mission,
    *,
    plan: Plan | None = None,
    snapshot: Snapshot | None = None,
    style: MapStyle | None = None,
) -> str:
    """The mission map as an SVG document (see :func:`draw_map`); same input, same bytes."""
    return draw_map(mission, plan=plan, snapshot=snapshot, style=style).svg
