"""``uavdsl render`` through the real Typer app: outputs by extension, options, exit codes."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.render.conftest import paper_mission_text, paper_trace_lines
from tests.render.tracebuilder import trace_text
from uavdsl.cli.root import app
from uavdsl.render import png

TINY = """\
mission tiny
radio range 3
move range 3
horizon 6
base hb at (0, 0)
relay r1 at (3, 0)
target t1 at (9, 0)
waypoint w1 at (6, 0)
uav u1 at hb
at step 2: fail r1
"""


@pytest.fixture
def tiny(tmp_path: Path) -> Path:
    path = tmp_path / "tiny.mission"
    path.write_text(TINY)
    return path


def render(*args: str | Path):
    return CliRunner().invoke(app, ["render", *map(str, args)])


def svg_root(path: Path) -> ET.Element:
    return ET.fromstring(path.read_bytes())


def test_render_writes_an_svg_map(tiny, tmp_path):
    out = tmp_path / "map.svg"
    result = render(tiny, "-o", out)
    assert result.exit_code == 0, result.output
    assert svg_root(out).tag.endswith("svg")
    assert len([e for e in svg_root(out).iter() if e.get("class") == "loc"]) == 4


def test_render_without_output_prints_the_svg(tiny):
    result = render(tiny)
    assert result.exit_code == 0
    assert result.stdout.startswith('<?xml version="1.0"') and result.stdout.endswith("</svg>\n")


def test_render_writes_a_png_when_a_backend_is_here(tiny, tmp_path):
    if not png.available_png_backends():
        pytest.skip("no PNG backend here")
    out = tmp_path / "map.png"
    assert render(tiny, "-o", out).exit_code == 0
    assert out.read_bytes().startswith(b"\x89PNG")


def test_png_without_a_backend_is_a_located_error_with_exit_2(tiny, tmp_path, monkeypatch):
    monkeypatch.setattr(png, "_cairosvg", lambda: None)
    monkeypatch.setattr(png, "find_chromium", lambda: None)
    out = tmp_path / "map.png"
    result = render(tiny, "-o", out)
    assert result.exit_code == 2
    assert f"{out}:1:1: E906 " in result.stderr and "Traceback" not in result.output
    assert not out.exists()


def test_plan_document_paths_are_drawn(tiny, tmp_path):
    plan = {
        "format": "uavdsl-plan/1", "mission": "tiny", "strategy": "aware", "optimal": True,
        "steps": 3, "metrics": {"length": 3, "staleness": 0, "targets": {}},
        "uavs": {"u1": {"start": [0, 0], "actions": [
            {"step": 0, "action": "move", "to": [3, 0]},
            {"step": 1, "action": "move", "to": [6, 0]},
            {"step": 2, "action": "move", "to": [9, 0]},
        ]}},
    }  # fmt: skip
    (tmp_path / "plan.json").write_text(json.dumps(plan))
    out = tmp_path / "plan.svg"
    assert render(tiny, "--plan", tmp_path / "plan.json", "-o", out).exit_code == 0
    (line,) = [e for e in svg_root(out).iter() if e.get("class") == "path"]
    assert len(line.get("points").split()) == 4
    snap = tmp_path / "step.svg"
    assert render(tiny, "--plan", tmp_path / "plan.json", "--step", 2, "-o", snap).exit_code == 0
    (marker,) = [e for e in svg_root(snap).iter() if e.get("class") == "uav"]
    assert marker.get("data-uav") == "u1"


def test_strategy_plans_on_the_fly(tiny, tmp_path):
    out = tmp_path / "plan.svg"
    result = render(tiny, "--strategy", "aware", "-o", out)
    assert result.exit_code == 0, result.output
    assert [e.get("data-uav") for e in svg_root(out).iter() if e.get("class") == "path"] == ["u1"]


def test_simulate_writes_a_replay_page(tiny, tmp_path):
    out = tmp_path / "replay.html"
    result = render(tiny, "--simulate", "-o", out)
    assert result.exit_code == 0, result.output
    html = out.read_text()
    assert '<script type="application/json" id="replay-data">' in html
    assert "uavdsl-trace/1" in html


def test_trace_replay_and_trace_snapshot(tmp_path):
    trace = tmp_path / "run.jsonl"
    trace.write_text(trace_text(paper_trace_lines()))
    mission = tmp_path / "relay_failure.mission"
    # The test trace's mission (with its link and nofly pair) as a file:
    mission.write_text(paper_mission_text())
    assert render(mission, "--trace", trace, "-o", tmp_path / "r.html").exit_code == 0
    out = tmp_path / "s.svg"
    assert render(mission, "--trace", trace, "--step", 7, "-o", out).exit_code == 0
    down = {e.get("data-node") for e in svg_root(out).iter() if e.get("class") == "relay down"}
    assert down == {"r5", "r6", "r7"}


@pytest.mark.parametrize(
    ("args", "code", "words"),
    [
        (["-o", "map.gif"], "E907", "write .svg, .png or .html"),
        (["-o", "r.html"], "E907", "needs --trace"),
        (["--step", "2"], "E907", "--step needs"),
        (["--trace", "run.jsonl", "-o", "s.svg"], "E907", "add --step N"),
        (["--plan", "p.json", "--strategy", "aware"], "E907", "either --plan or --strategy"),
        (["--plan", "missing.json"], "E901", "cannot read"),
        (["--trace", "run.jsonl", "-o", "r.html"], "E904", "not 'tiny'"),
    ],
)
def test_impossible_requests_exit_2_with_a_located_diagnostic(
    tiny, tmp_path, monkeypatch, args, code, words
):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "run.jsonl").write_text(trace_text(paper_trace_lines()))
    result = render(tiny, *args)
    assert result.exit_code == 2, result.output
    assert f": {code} " in result.stderr and words in result.stderr
    assert "Traceback" not in result.output


def test_a_step_beyond_the_trace_is_out_of_range(tmp_path):
    trace = tmp_path / "run.jsonl"
    trace.write_text(trace_text(paper_trace_lines()))
    mission = tmp_path / "relay_failure.mission"
    mission.write_text(paper_mission_text())
    result = render(mission, "--trace", trace, "--step", 11, "-o", tmp_path / "s.svg")
    assert result.exit_code == 2 and "E905 step 11 is not in the trace" in result.stderr


def test_a_mission_with_errors_shows_the_front_end_diagnostics(tmp_path):
    bad = tmp_path / "bad.mission"
    bad.write_text("mission bad\nradio range 0\n")
    result = render(bad, "-o", tmp_path / "map.svg")
    assert result.exit_code == 2
    assert "bad.mission:" in result.stderr and "Traceback" not in result.output
