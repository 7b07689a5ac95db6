"""``uavdsl export`` through the real command line: files, messages, exit codes, safety."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from pymavlink import mavwp
from typer.testing import CliRunner

from tests.export.conftest import PATHS, RENDEZVOUS
from uavdsl.cli import app

runner = CliRunner()
UPDATE = os.environ.get("UAVDSL_UPDATE_GOLDEN") == "1"


@pytest.fixture
def files(tmp_path: Path, monkeypatch) -> Path:
    """rendezvous.mission and plan.json (the hand-written plan) in the current directory."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "rendezvous.mission").write_text(RENDEZVOUS, encoding="utf-8")
    plan = {
        "format": "uavdsl-plan/1",
        "mission": "rendezvous",
        "strategy": "aware",
        "optimal": True,
        "uavs": {
            u: {
                "start": list(path[0]),
                "actions": [
                    {"step": s, "action": "move", "to": list(path[s + 1])}
                    if path[s + 1] != path[s]
                    else {"step": s, "action": "stay"}
                    for s in range(len(path) - 1)
                ],
            }
            for u, path in PATHS.items()
        },
    }
    (tmp_path / "plan.json").write_text(json.dumps(plan), encoding="utf-8")
    return tmp_path


def export(*args: str):
    return runner.invoke(app, ["export", "rendezvous.mission", *args])


def test_qgc_writes_one_plan_per_uav_and_says_who_was_raised(files: Path) -> None:
    result = export("--plan", "plan.json", "--format", "qgc", "-o", "out")
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in (files / "out").iterdir()) == ["u1.plan", "u2.plan"]
    doc = json.loads((files / "out" / "u2.plan").read_text(encoding="utf-8"))
    assert doc["fileType"] == "Plan" and doc["mission"]["items"][0]["Altitude"] == 50
    assert "vertical separation: u2 flies at 50 m (+1 x 10 m)" in result.stderr
    assert "shares (0, 0) with u1 at step 0" in result.stderr


def test_wpl_files_load_in_pymavlink(files: Path) -> None:
    result = export("--plan", "plan.json", "--format", "wpl", "-o", "out", "--end", "rtl")
    assert result.exit_code == 0, result.output
    loader = mavwp.MAVWPLoader()
    assert loader.load(str(files / "out" / "u1.waypoints")) == 1 + 1 + 1 + 5 + 1
    assert loader.wp(loader.count() - 1).command == 20  # MAV_CMD_NAV_RETURN_TO_LAUNCH


def test_geojson_to_a_file_and_to_stdout(files: Path) -> None:
    assert export("--plan", "plan.json", "--format", "geojson", "-o", "m.geojson").exit_code == 0
    written = json.loads((files / "m.geojson").read_text(encoding="utf-8"))
    shown = export("--plan", "plan.json", "--format", "geojson", "-o", "-")
    assert shown.exit_code == 0
    assert json.loads(shown.stdout) == written


def test_the_separation_option_sets_the_offset(files: Path) -> None:
    result = export("--plan", "plan.json", "--format", "qgc", "-o", "out", "--separation", "25")
    assert result.exit_code == 0
    doc = json.loads((files / "out" / "u2.plan").read_text(encoding="utf-8"))
    assert doc["mission"]["items"][0]["Altitude"] == 65


def test_the_same_input_gives_the_same_bytes(files: Path) -> None:
    export("--plan", "plan.json", "--format", "qgc", "-o", "a")
    export("--plan", "plan.json", "--format", "qgc", "-o", "b")
    assert (files / "a" / "u1.plan").read_bytes() == (files / "b" / "u1.plan").read_bytes()


def test_a_mission_without_origin_says_which_statement_to_add(files: Path) -> None:
    lines = RENDEZVOUS.splitlines(keepends=True)
    text = "".join(line for line in lines if not line.startswith(("origin", "cell")))
    (files / "rendezvous.mission").write_text(text, encoding="utf-8")
    result = export("--plan", "plan.json", "--format", "qgc", "-o", "out")
    assert result.exit_code == 2
    assert "rendezvous.mission:1:1: E921 mission `rendezvous` has no `origin`" in result.stderr
    assert "add `origin LATITUDE, LONGITUDE` and `cell N m`" in result.stderr
    assert not (files / "out").exists()


def test_the_export_never_writes_over_an_input(files: Path) -> None:
    before = (files / "rendezvous.mission").read_bytes()
    result = export("--plan", "plan.json", "--format", "geojson", "-o", "rendezvous.mission")
    assert result.exit_code == 2 and "E907" in result.stderr
    assert (files / "rendezvous.mission").read_bytes() == before
    result = export("--plan", "plan.json", "--format", "geojson", "-o", "./plan.json")
    assert result.exit_code == 2 and "E907" in result.stderr


def test_per_uav_formats_need_a_directory(files: Path) -> None:
    (files / "taken").write_text("x", encoding="utf-8")
    result = export("--plan", "plan.json", "--format", "qgc", "-o", "taken")
    assert result.exit_code == 2 and "OUT must be a directory" in result.stderr
    assert (files / "taken").read_text(encoding="utf-8") == "x"


def test_ardupilot_gets_whole_second_holds(files: Path) -> None:
    result = export("--plan", "plan.json", "--format", "qgc", "-o", "o", "--firmware", "ardupilot")
    assert result.exit_code == 0, result.output
    doc = json.loads((files / "o" / "u1.plan").read_text(encoding="utf-8"))
    assert doc["mission"]["firmwareType"] == 3
    holds = [i["params"][0] for i in doc["mission"]["items"] if i["command"] == 16]
    assert all(h == int(h) for h in holds)


def test_plan_and_strategy_together_are_refused(files: Path) -> None:
    result = export("--plan", "plan.json", "--strategy", "aware", "--format", "qgc", "-o", "o")
    assert result.exit_code == 2 and "either --plan or --strategy" in result.stderr


def test_a_plan_of_another_mission_is_refused(files: Path) -> None:
    doc = json.loads((files / "plan.json").read_text(encoding="utf-8"))
    doc["mission"] = "other"
    (files / "plan.json").write_text(json.dumps(doc), encoding="utf-8")
    result = export("--plan", "plan.json", "--format", "qgc", "-o", "out")
    assert result.exit_code == 2 and "E902" in result.stderr


def test_without_a_plan_the_mission_is_planned_on_the_fly(files: Path) -> None:
    small = (
        "mission small\nradio range 3\nmove range 3\norigin 47.397742, 8.545594\ncell 25 m\n"
        "base hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
    )
    (files / "small.mission").write_text(small, encoding="utf-8")
    result = runner.invoke(app, ["export", "small.mission", "--format", "qgc", "-o", "out"])
    assert result.exit_code == 0, result.output
    items = json.loads((files / "out" / "u1.plan").read_text(encoding="utf-8"))["mission"]["items"]
    assert [i["command"] for i in items] == [22, 178, 16, 16, 17]
    assert "vertical separation: not needed" in result.stderr


def test_no_plan_exits_1_and_writes_nothing(files: Path) -> None:
    unreachable = (
        "mission np\nradio range 3\nmove range 3\nhorizon 3\norigin 47.4, 8.5\ncell 25 m\n"
        "base hb at (0, 0)\ntarget t1 at (30, 0)\nuav u1 at hb\n"
    )
    (files / "np.mission").write_text(unreachable, encoding="utf-8")
    result = runner.invoke(app, ["export", "np.mission", "--format", "qgc", "-o", "out"])
    assert result.exit_code == 1
    assert "no plan to export" in result.stderr
    assert not (files / "out").exists()


BUNDLED = Path(__file__).resolve().parents[2] / "missions" / "relay_failure_geo.mission"
GOLDEN = Path(__file__).parent / "golden"


@pytest.mark.parametrize("uav", ["u1", "u2"])
def test_the_bundled_mission_exports_its_golden_plans(tmp_path: Path, uav: str) -> None:
    # The plan document is `uavdsl plan missions/relay_failure_geo.mission -o ...`, kept
    # so that this test does not plan; the .plan files are what QGroundControl opens.
    out = tmp_path / "out"
    result = runner.invoke(
        app,
        [
            "export",
            str(BUNDLED),
            "--plan",
            str(GOLDEN / "relay_failure_geo.plan.json"),
            "--format",
            "qgc",
            "-o",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    actual = (out / f"{uav}.plan").read_text(encoding="utf-8")
    golden = GOLDEN / f"relay_failure_geo_{uav}.plan"
    if UPDATE:
        golden.write_text(actual, encoding="utf-8")
    assert actual == golden.read_text(encoding="utf-8")
