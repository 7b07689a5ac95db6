"""Issue 14, defect 8: plans and traces that were read too leniently.

``"optimal": "false"`` read as true, ``"objectives": "length"`` became six
letters and ``["speed"]`` was accepted, steps of ``1.9``, ``" 1 "`` or
``true`` were accepted; ``simulate --plan`` and ``render --plan`` ran
teleporting or off-lattice plans that ``check`` rejects; ``simulate --plan P
--strategy S`` ignored ``--strategy``; a U+2028 inside a trace string split
its line. Each is now refused with a coded diagnostic (or read correctly).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.security.conftest import run
from tests.security.documents import plan_document, plan_readers, trace_lines


def _write(tmp: Path, doc: dict) -> Path:
    path = tmp / "plan.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    return path


@pytest.mark.parametrize(
    ("change", "reason"),
    [
        (lambda d: d.update(optimal="false"), "optimal must be true or false"),
        (lambda d: d.update(optimal=0), "optimal must be true or false"),
        (lambda d: d.update(objectives="length"), "objectives must be a list"),
        (lambda d: d.update(objectives=["speed"]), "'speed' is not one of length, staleness"),
        (lambda d: d.update(objectives=["length", "length"]), "listed once"),
        (lambda d: d["uavs"]["u1"]["actions"][0].update(step=1.9), "step must be an integer"),
        (lambda d: d["uavs"]["u1"]["actions"][0].update(step=" 0 "), "step must be an integer"),
        (lambda d: d["uavs"]["u1"]["actions"][0].update(step=False), "step must be an integer"),
        (lambda d: d.update(steps=True), "steps must be an integer"),
        (lambda d: d["metrics"].update(length=1.0), "length must be an integer"),
    ],
)
def test_wrong_types_are_refused_everywhere(
    mission: Path, tmp_path: Path, change, reason: str
) -> None:
    doc = plan_document(mission)
    change(doc)
    path = _write(tmp_path, doc)
    for args in plan_readers(mission, path, tmp_path):
        result = run(*args, codes=(2,))
        assert f"{path}:1:1: E901 " in result.stderr and reason in result.stderr, result.stderr


def test_the_planners_own_document_is_read_back(mission: Path, tmp_path: Path) -> None:
    path = _write(tmp_path, plan_document(mission))
    assert "valid" in run("check", mission, path, codes=(0,)).stdout
    run("simulate", mission, "--plan", path, codes=(0,))
    run("render", mission, "--plan", path, "-o", tmp_path / "p.svg", codes=(0,))


@pytest.mark.parametrize(
    ("to", "problem"),
    [([3, 3], "P106 not-a-location"), ([90, 0], "P106 not-a-location")],
)
def test_simulate_and_render_refuse_what_check_rejects(
    mission: Path, tmp_path: Path, to: list[int], problem: str
) -> None:
    doc = plan_document(mission)
    doc["uavs"]["u1"]["actions"] = [{"step": 0, "action": "move", "to": to}]
    path = _write(tmp_path, doc)
    assert problem.split()[0] in run("check", mission, path, codes=(1,)).stdout
    for args in plan_readers(mission, path, tmp_path)[1:]:
        result = run(*args, codes=(2,))
        assert f"{path}:1:1: E902 {problem}" in result.stderr, result.stderr


def test_a_teleport_is_refused_before_simulating(tmp_path: Path) -> None:
    mission = tmp_path / "line.mission"
    mission.write_text(
        "mission m\nradio range 30\nmove range 3\nhorizon 8\nbase hb at (0, 0)\n"
        "target t1 at (9, 0)\nwaypoints from (0, 0) to (9, 0) step 3\nuav u1 at hb\n",
        encoding="utf-8",
    )
    doc = plan_document(mission)
    doc["uavs"]["u1"]["actions"] = [{"step": 0, "action": "move", "to": [9, 0]}]
    doc["steps"] = 1
    path = _write(tmp_path, doc)
    for args in plan_readers(mission, path, tmp_path)[1:]:
        result = run(*args, codes=(2,))
        assert "E902 P102 illegal-move" in result.stderr, result.stderr


def test_plan_and_strategy_together_are_an_error(mission: Path, tmp_path: Path) -> None:
    path = _write(tmp_path, plan_document(mission))
    result = run("simulate", mission, "--plan", path, "--strategy", "unaware", codes=(2,))
    assert "either --plan or --strategy" in result.stderr


def test_a_line_separator_inside_a_trace_string_stays_in_its_line(
    mission: Path, tmp_path: Path
) -> None:
    lines = trace_lines(mission, tmp_path)
    step = json.loads(lines[1])
    step.setdefault("agents", {})["u1"] = {"note": "first\u2028second\x85third\x0cfourth"}
    lines[1] = json.dumps(step, ensure_ascii=False)
    assert "\u2028" in lines[1]
    path = tmp_path / "sep.jsonl"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    out = tmp_path / "r.html"
    run("render", mission, "--trace", path, "-o", out, codes=(0,))
    assert "first" in out.read_text(encoding="utf-8")
