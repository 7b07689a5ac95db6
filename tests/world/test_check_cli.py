"""``uavdsl check FILE PLAN`` through the real Typer app: reports and exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from uavdsl.checks.files import load_checked
from uavdsl.cli import app
from uavdsl.plan import Plan
from uavdsl.world.metrics import evaluate

MISSION = """\
mission line
radio range 2
move range 1
horizon 6
base hb at (0, 0)
relay r1 at (2, 0)
target t1 at (4, 0)
waypoint w1 at (1, 0)
waypoint w3 at (3, 0)
uav u1 at hb
"""

runner = CliRunner()


@pytest.fixture
def mission_file(tmp_path: Path) -> Path:
    path = tmp_path / "line.mission"
    path.write_text(MISSION, encoding="utf-8")
    return path


def write_plan(tmp_path: Path, mission_file: Path, xs, strategy="aware", *, as_yaml=False):
    mission = load_checked(mission_file)
    path = tuple((x, 0) for x in xs)
    metrics = evaluate(mission, {"u1": path}, strategy).metrics
    doc = Plan(mission.name, strategy, True, {"u1": path}, metrics).to_dict()
    target = tmp_path / ("plan.yaml" if as_yaml else "plan.json")
    target.write_text(yaml.safe_dump(doc) if as_yaml else json.dumps(doc), encoding="utf-8")
    return target


def run(*args: object):
    return runner.invoke(app, ["check", *map(str, args)])


def test_a_valid_plan_exits_0_and_shows_the_metrics(tmp_path, mission_file):
    plan = write_plan(tmp_path, mission_file, [0, 1, 2, 3, 4])
    result = run(mission_file, plan)
    assert result.exit_code == 0, result.output
    assert "strategy aware: valid" in result.stdout
    assert "t1 taken/received  4/4" in result.stdout


def test_a_yaml_plan_is_read_by_its_content(tmp_path, mission_file):
    plan = write_plan(tmp_path, mission_file, [0, 1, 2, 3, 4], as_yaml=True)
    assert run(mission_file, plan).exit_code == 0


def test_an_illegal_move_exits_1_and_names_the_places(tmp_path, mission_file):
    plan = write_plan(tmp_path, mission_file, [0, 2, 3, 4])
    result = run(mission_file, plan)
    assert result.exit_code == 1
    assert "P102 illegal-move [step 0]: u1 moves at step 0 from hb (0, 0) to r1 (2, 0)" in (
        result.stdout
    )


def test_a_plan_that_fails_in_the_real_world_exits_1(tmp_path, mission_file):
    plan = write_plan(tmp_path, mission_file, [0, 1, 2, 3, 4, 4], strategy="optimistic")
    text = (tmp_path / "plan.json").read_text()
    # Keep the plan but make the real world miss the goal: the UAV ends out of range.
    doc = json.loads(text)
    doc["uavs"]["u1"]["actions"] = [
        {"step": 0, "action": "move", "to": [1, 0]},
        {"step": 1, "action": "move", "to": [2, 0]},
        {"step": 2, "action": "move", "to": [3, 0]},
    ]
    doc["metrics"] = {"length": None, "targets": {"t1": {"taken": None, "received": None}}}
    plan.write_text(json.dumps(doc))
    result = run(mission_file, plan)
    assert result.exit_code == 1
    assert "P202 goal-not-reached" in result.stdout
    assert "P201 metrics-mismatch" not in result.stdout


def test_json_output_is_the_documented_report(tmp_path, mission_file):
    plan = write_plan(tmp_path, mission_file, [0, 1, 2, 3, 4, 3, 2, 1, 0], strategy="unaware")
    result = run(mission_file, plan, "--format", "json")
    assert result.exit_code == 1  # nine positions: past the horizon 6
    report = json.loads(result.stdout)
    assert report["plan"] == str(plan)
    assert report["valid"] is False
    assert [p["code"] for p in report["problems"]] == ["P105"]
    assert report["metrics"]["real"]["length"] == 4
    assert report["metrics"]["predicted"]["length"] is None  # unaware: home only at step 8


def test_a_malformed_plan_exits_2(tmp_path, mission_file):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({"format": "something-else/9"}))
    result = run(mission_file, plan)
    assert result.exit_code == 2
    assert "not a plan document" in result.stderr and "uavdsl-plan/1" in result.stderr


def test_a_plan_that_is_neither_json_nor_yaml_exits_2(tmp_path, mission_file):
    broken_json = tmp_path / "plan.json"
    broken_json.write_text('{"format": ')
    result = run(mission_file, broken_json)
    assert result.exit_code == 2 and "not valid JSON" in result.stderr
    broken_yaml = tmp_path / "plan.yaml"
    broken_yaml.write_text("uavs: [unclosed\n")
    result = run(mission_file, broken_yaml)
    assert result.exit_code == 2 and "not valid YAML" in result.stderr


def test_a_missing_plan_file_exits_2(tmp_path, mission_file):
    result = run(mission_file, tmp_path / "absent.json")
    assert result.exit_code == 2
    assert "cannot read the plan" in result.stderr


def test_a_mission_with_errors_exits_2_with_its_diagnostics(tmp_path, mission_file):
    bad = tmp_path / "bad.mission"
    bad.write_text(MISSION.replace("uav u1 at hb", "uav u1 at nowhere"), encoding="utf-8")
    plan = write_plan(tmp_path, mission_file, [0, 1])
    result = run(bad, plan)
    assert result.exit_code == 2
    assert f"{bad}:10:" in result.stderr
    assert "nowhere" in result.stderr


def test_a_missing_mission_file_exits_2(tmp_path, mission_file):
    plan = write_plan(tmp_path, mission_file, [0, 1])
    result = run(tmp_path / "absent.mission", plan)
    assert result.exit_code == 2
    assert result.stderr.strip()
