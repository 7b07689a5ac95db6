"""`uavdsl render` of a geo-referenced mission: axes in metres, the origin's coordinates."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from tests.export.conftest import RENDEZVOUS, mission_from
from uavdsl.render.mapview import render_map

SVG = "{http://www.w3.org/2000/svg}"


def texts(svg: str, cls: str) -> list[str]:
    root = ET.fromstring(svg.encode("utf-8"))
    return [
        "".join(e.itertext())
        for e in root.iter(f"{SVG}text")
        if cls in (e.get("class") or "").split() or cls == "*"
    ]


def tick_labels(svg: str) -> list[str]:
    root = ET.fromstring(svg.encode("utf-8"))
    ticks = next(g for g in root.iter(f"{SVG}g") if g.get("class") == "ticks")
    return [e.text for e in ticks if e.get("class") is None]


def test_a_geo_referenced_map_is_labelled_in_metres_with_its_origin(rendezvous) -> None:
    svg = render_map(rendezvous)
    assert texts(svg, "axis-unit") == ["metres east of the origin", "metres north"]
    (geo,) = texts(svg, "geo")
    assert geo.startswith("origin (0, 0) at 47.397742°N 8.545594°E (WGS84) · cell 20 m")
    # The grid spans 0..6 units of 20 m: ticks at round metre values up to 120 m.
    assert "120" in tick_labels(svg) and "6" not in tick_labels(svg)


def test_southern_and_western_origins_say_so() -> None:
    mission = mission_from(RENDEZVOUS.replace("47.397742, 8.545594", "-33.9, -70.5"))
    (geo,) = texts(render_map(mission), "geo")
    assert "33.900000°S 70.500000°W" in geo


def test_a_map_without_origin_keeps_grid_units() -> None:
    lines = RENDEZVOUS.splitlines(keepends=True)
    plain = mission_from("".join(line for line in lines if not line.startswith(("origin", "cell"))))
    svg = render_map(plain)
    assert texts(svg, "axis-unit") == [] and texts(svg, "geo") == []
    assert "6" in tick_labels(svg)
