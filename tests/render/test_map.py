"""The SVG mission map: structure, scale, orientation, paths, snapshots, golden bytes."""

from __future__ import annotations

import os
import re
import xml.etree.ElementTree as ET
from pathlib import Path

from tests.render.conftest import U1, U2, paper_mission, paper_plan, paper_trace, small_mission
from tests.support.missions import tiny_mission
from uavdsl.model import Mission
from uavdsl.render.mapview import MapStyle, draw_map, fixed_radio_links, render_map
from uavdsl.render.snapshot import snapshot_from_plan, snapshot_from_trace

NS = {"s": "http://www.w3.org/2000/svg"}
GOLDEN = Path(__file__).parent / "golden"


def parse(svg: str) -> ET.Element:
    return ET.fromstring(svg.encode("utf-8"))


def with_class(root: ET.Element, tag: str, cls: str) -> list[ET.Element]:
    return [e for e in root.iter(f"{{{NS['s']}}}{tag}") if cls in (e.get("class") or "").split()]


def circle_centre(e: ET.Element) -> tuple[float, float]:
    return float(e.get("cx", "nan")), float(e.get("cy", "nan"))


def test_map_is_valid_svg_with_one_dot_per_location():
    m = paper_mission()
    root = parse(render_map(m))
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    assert len(with_class(root, "circle", "loc")) == len(m.locations) == 64


def test_map_has_a_symbol_per_object_and_a_range_circle_per_fixed_radio_node():
    m = paper_mission()
    root = parse(render_map(m))
    assert len(with_class(root, "polygon", "relay")) == 7
    assert len(with_class(root, "polygon", "target")) == 3
    assert len(with_class(root, "rect", "base")) == 1
    ranges = with_class(root, "circle", "range")
    assert sorted(e.get("data-node") for e in ranges) == sorted(["hb", *m.relays])
    assert all(e.get("stroke-dasharray") and float(e.get("fill-opacity")) < 0.2 for e in ranges)
    starts = [e for e in root.iter() if e.get("class") == "uav-start"]
    assert [e.get("data-uav") for e in starts] == ["u1", "u2"]


def test_map_draws_neighbour_pairs_as_one_path_and_special_pairs_apart():
    m = paper_mission()
    root = parse(render_map(m))
    (path,) = with_class(root, "path", "neighbours")
    pairs = sum(len(ns) for ns in m.neighbours.values()) // 2
    assert path.get("d").count("M") == pairs
    assert len(with_class(root, "line", "link-pair")) == 1
    assert len([e for e in root.iter() if e.get("class") == "nofly"]) == 1


def test_map_draws_the_radio_links_between_fixed_nodes():
    m = paper_mission()
    root = parse(render_map(m))
    drawn = {e.get("data-link") for e in with_class(root, "line", "radio-link")}
    assert drawn == {f"{a} {b}" for a, b in fixed_radio_links(m)}
    assert "hb r1" in drawn and "hb r3" not in drawn  # (6, 6) is sqrt(72) > 7 from the base


def test_map_has_a_legend_and_a_title_with_the_ranges():
    root = parse(render_map(paper_mission()))
    entries = [e.text for e in with_class(root, "text", "legend-entry")]
    assert "relay (7)" in entries and "target (3)" in entries and "radio range 7" in entries
    (title,) = with_class(root, "text", "title")
    assert title.text == "mission relay_failure"
    (ranges,) = with_class(root, "text", "ranges")
    assert "radio range 7" in ranges.text and "move range 3" in ranges.text


def test_y_axis_points_up_and_the_map_is_to_scale():
    m = tiny_mission(targets={"t1": (0, 6)}, uavs={"u1": "hb"}, locations=[(3, 0)])
    root = parse(render_map(m))
    assert m.locations == ((0, 0), (0, 6), (3, 0))  # dots are drawn in this order
    (x0, y0), (_, y6), (x3, y3) = [circle_centre(e) for e in with_class(root, "circle", "loc")]
    assert y3 == y0
    assert y6 < y0  # (0, 6) is drawn above (0, 0)
    assert x3 > x0
    assert abs((x3 - x0) * 2 - (y0 - y6)) < 0.02  # 3 units across = half of 6 units up


def test_plan_paths_are_one_polyline_per_uav_with_step_numbers():
    drawing = draw_map(paper_mission(), plan=paper_plan())
    root = parse(drawing.svg)
    lines = with_class(root, "polyline", "path")
    assert [e.get("data-uav") for e in lines] == ["u1", "u2"]
    assert len(lines[0].get("points").split()) == len(U1)
    assert lines[0].get("stroke") != lines[1].get("stroke")
    # Shared segments stay visible: the same location is drawn at different pixels per UAV.
    assert lines[0].get("points").split()[0] != lines[1].get("points").split()[0]
    numbers = [e.text for e in with_class(root, "text", "step-num") if e.get("data-uav") == "u2"]
    assert "5-6" in numbers and "4,7" in numbers  # u2 stays at (9, 15); passes (9, 12) twice
    assert len(numbers) == len(set(U2))


def test_snapshot_from_plan_places_uavs_and_links_at_that_step():
    m, plan = paper_mission(), paper_plan()
    snap = snapshot_from_plan(m, plan, 4)
    assert snap.uavs == {"u1": U1[4], "u2": U2[4]}
    root = parse(render_map(m, plan=plan, snapshot=snap))
    markers = [e for e in root.iter() if e.get("class") == "uav"]
    assert [e.get("data-uav") for e in markers] == ["u1", "u2"]
    links = {e.get("data-link") for e in with_class(root, "line", "radio-link")}
    assert links == {f"{a} {b}" for a, b in snap.links}
    assert "r5 u2" in links  # u2 at (9, 12) stands on r5
    (line,) = with_class(root, "text", "snapshot")
    assert line.text.startswith("step 4 (plan)")


def test_snapshot_from_trace_greys_and_crosses_the_nodes_that_are_down():
    m, trace = paper_mission(), paper_trace()
    root = parse(render_map(m, snapshot=snapshot_from_trace(trace, 7)))
    down = {e.get("data-node") for e in root.iter() if "down" in (e.get("class") or "").split()}
    assert down == {"r5", "r6", "r7"}
    assert len([e for e in root.iter() if e.get("class") == "down-marks"][0]) == 3
    holdings = {e.get("data-node"): e.text for e in with_class(root, "text", "holding")}
    assert holdings["u1"] == "t1"


def test_snapshot_of_a_later_step_moves_the_uavs():
    m, trace = paper_mission(), paper_trace()

    def centres(step: int) -> list[tuple[float, float]]:
        root = parse(render_map(m, snapshot=snapshot_from_trace(trace, step)))
        markers = [e for e in root.iter() if e.get("class") == "uav"]
        return [circle_centre(g.find("s:circle", NS)) for g in markers]

    assert centres(2) != centres(5)


def test_same_input_gives_the_same_bytes():
    m, plan = paper_mission(), paper_plan()
    assert render_map(m, plan=plan) == render_map(paper_mission(), plan=paper_plan())
    assert not re.search(r"\d\.\d{3}", render_map(m, plan=plan))  # at most two decimals


def _big_mission(n: int) -> Mission:
    side = int(n**0.5)
    locations = [(x, y) for x in range(0, side * 2, 2) for y in range(0, side * 2, 2)]
    relays = {f"r{i}": locations[i * 5] for i in range(1, 60)}
    return tiny_mission(
        targets={"t1": locations[-1]},
        uavs={"u1": "hb"},
        relays=relays,
        locations=locations,
        radio_range=6,
        move_range=3,
    )


def test_big_missions_stay_light_and_labels_are_capped():
    m = _big_mission(400)
    style = MapStyle(max_labels=20, max_neighbour_pairs=500)
    root = parse(render_map(m, style=style))
    assert len(with_class(root, "circle", "loc")) == len(m.locations)
    assert not with_class(root, "path", "neighbours")
    entries = [e.text for e in with_class(root, "text", "legend-entry")]
    assert any("not drawn" in t for t in entries)
    assert len(with_class(root, "text", "label")) == 20
    width = int(root.get("width"))
    assert width < 1200  # scaled to fit, whatever the grid's extent


def test_golden_svg_of_the_small_mission():
    """Regenerate with UAVDSL_UPDATE_GOLDEN=1 after a deliberate change, and look at it."""
    svg = render_map(small_mission())
    golden = GOLDEN / "small.svg"
    if os.environ.get("UAVDSL_UPDATE_GOLDEN") == "1":
        golden.parent.mkdir(exist_ok=True)
        golden.write_text(svg, encoding="utf-8")
    assert svg == golden.read_text(encoding="utf-8")
