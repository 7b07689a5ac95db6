"""``uavdsl simulate`` through the real Typer app: formats, trace, exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import yaml
from typer.testing import CliRunner

from uavdsl.cli.app import app

MISSIONS = Path(__file__).resolve().parents[2] / "missions"
runner = CliRunner()


def test_text_narrative_and_exit_0_on_success():
    r = runner.invoke(app, ["simulate", str(MISSIONS / "blocked_corridor.mission")])
    assert r.exit_code == 0, r.output
    assert "u1's move was refused" in r.output
    assert "u1: explains it by block((6,3),(9,3))" in r.output
    assert "mission succeeded" in r.output
    assert "plan (predicted)" in r.output


def test_no_replan_fails_with_exit_1():
    r = runner.invoke(app, ["simulate", str(MISSIONS / "blocked_corridor.mission"), "--no-replan"])
    assert r.exit_code == 1
    assert "mission FAILED" in r.output


def test_json_report_and_trace(tmp_path):
    trace = tmp_path / "run.jsonl"
    r = runner.invoke(
        app,
        [
            "simulate",
            str(MISSIONS / "uav_abort.mission"),
            "--format",
            "json",
            "--trace",
            str(trace),
        ],
    )
    assert r.exit_code == 0, r.output
    doc = json.loads(r.output)
    assert doc["success"] is True
    assert doc["agents"]["u1"]["explanations"][0]["hypotheses"] == ["aborted(u2)"]
    lines = trace.read_text().splitlines()
    assert json.loads(lines[0])["format"] == "uavdsl-trace/1"
    assert "summary" in json.loads(lines[-1])


def test_yaml_report_with_a_plan_file(tmp_path):
    plan_file = tmp_path / "plan.json"
    r = runner.invoke(app, ["plan", str(MISSIONS / "relay_repair.mission"), "--format", "json"])
    assert r.exit_code == 0, r.output
    plan_file.write_text(r.output)
    r = runner.invoke(
        app,
        [
            "simulate",
            str(MISSIONS / "relay_repair.mission"),
            "--plan",
            str(plan_file),
            "--format",
            "yaml",
        ],
    )
    assert r.exit_code == 0, r.output
    assert yaml.safe_load(r.output)["success"] is True


def test_a_bad_mission_file_exits_2_with_diagnostics(tmp_path):
    bad = tmp_path / "bad.mission"
    bad.write_text("mission bad\nradio range 0\n")
    r = runner.invoke(app, ["simulate", str(bad)])
    assert r.exit_code == 2
    assert "bad.mission:" in r.output


def test_a_malformed_plan_exits_2(tmp_path):
    plan_file = tmp_path / "plan.json"
    plan_file.write_text('{"format": "nope"}')
    r = runner.invoke(
        app, ["simulate", str(MISSIONS / "relay_repair.mission"), "--plan", str(plan_file)]
    )
    assert r.exit_code == 2
    assert "not a plan document" in r.output
