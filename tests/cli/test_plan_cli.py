"""``uavdsl compile`` and ``uavdsl plan`` through the real Typer app: formats and exit codes."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from tests.support.missions import BRIDGE_LINE
from uavdsl.cli.root import app
from uavdsl.plan import Plan

runner = CliRunner()


def _mission(tmp_path: Path, text: str = BRIDGE_LINE, name: str = "m.mission") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_plan_text_shows_steps_contacts_and_metrics(tmp_path: Path) -> None:
    result = runner.invoke(app, ["plan", str(_mission(tmp_path))])
    assert result.exit_code == 0, result.output
    out = result.stdout
    assert "step" in out and "in contact with base" in out
    assert "length: 4" in out and "total staleness: 0" in out
    assert "optimal: yes" in out
    assert "hb" in out  # locations are shown by label


def test_plan_json_is_the_plan_document(tmp_path: Path) -> None:
    result = runner.invoke(app, ["plan", str(_mission(tmp_path)), "--format", "json"])
    assert result.exit_code == 0, result.output
    plan = Plan.from_dict(json.loads(result.stdout))
    assert plan.metrics.length == 4 and plan.optimal and plan.strategy == "aware"


def test_plan_yaml_and_output_file_by_extension(tmp_path: Path) -> None:
    out = tmp_path / "plan.yaml"
    result = runner.invoke(
        app, ["plan", str(_mission(tmp_path)), "--format", "yaml", "-o", str(out)]
    )
    assert result.exit_code == 0, result.output
    assert Plan.from_dict(yaml.safe_load(result.stdout)).metrics.length == 4
    assert Plan.from_dict(yaml.safe_load(out.read_text())).metrics.length == 4


def test_plan_json_is_deterministic(tmp_path: Path) -> None:
    path = _mission(tmp_path)
    first = runner.invoke(app, ["plan", str(path), "--format", "json"]).stdout
    second = runner.invoke(app, ["plan", str(path), "--format", "json"]).stdout
    assert first == second


def test_stats_are_added_to_the_document(tmp_path: Path) -> None:
    result = runner.invoke(app, ["plan", str(_mission(tmp_path)), "--format", "json", "--stats"])
    stats = json.loads(result.stdout)["extra"]["stats"]
    assert stats["optimal"] is True and stats["horizon"] == 4 and stats["atoms"] > 0


def test_progress_lines_go_to_stderr(tmp_path: Path) -> None:
    result = runner.invoke(app, ["plan", str(_mission(tmp_path)), "--progress"])
    assert "horizon 0: unsat" in result.stderr
    assert "horizon 4: optimum" in result.stderr
    assert "horizon" not in result.stdout.splitlines()[0]


def test_strategy_all_compares_prediction_and_real_world(tmp_path: Path) -> None:
    result = runner.invoke(app, ["plan", str(_mission(tmp_path)), "--strategy", "all"])
    assert result.exit_code == 0, result.output
    lines = {line.split()[0]: line.split() for line in result.stdout.splitlines() if line}
    assert lines["aware"][1:6] == ["4", "0", "4", "0", "yes"]
    assert lines["unaware"][1] == "8"
    doc = json.loads(
        runner.invoke(
            app, ["plan", str(_mission(tmp_path)), "--strategy", "all", "--format", "json"]
        ).stdout
    )
    assert set(doc["strategies"]) == {"aware", "optimistic", "unaware"}
    assert doc["strategies"]["aware"]["real"]["length"] == 4


def test_no_plan_exits_1_with_the_reason(tmp_path: Path) -> None:
    path = _mission(tmp_path, BRIDGE_LINE.replace("horizon 10", "horizon 3"))
    result = runner.invoke(app, ["plan", str(path)])
    assert result.exit_code == 1
    assert "no plan reaches the goal within horizon 3" in result.stdout
    assert "help: raise the horizon to at least 4" in result.stdout


def test_an_unreachable_target_is_not_advised_a_larger_horizon(tmp_path: Path) -> None:
    path = tmp_path / "unreachable.mission"
    path.write_text(
        "mission unreachable\nradio range 7\nmove range 3\nbase hb at (0, 0)\n"
        "target t1 at (30, 30)\nwaypoints from (0, 0) to (6, 6) step 3\nuav u1 at hb\n"
    )
    result = runner.invoke(app, ["plan", str(path)])
    assert result.exit_code == 1
    assert "cause: W101 no UAV can reach target `t1`" in result.stdout
    assert "horizon" not in result.stdout.split("help:")[1]
    assert "help: connect the target" in result.stdout


def test_bad_mission_exits_2_with_diagnostics(tmp_path: Path) -> None:
    path = _mission(tmp_path, BRIDGE_LINE.replace("target t1 at (4, 0)", "target t1 at nowhere"))
    result = runner.invoke(app, ["plan", str(path)])
    assert result.exit_code == 2
    assert f"{path}:" in result.stderr
    assert "Traceback" not in result.output


def test_missing_file_exits_2(tmp_path: Path) -> None:
    result = runner.invoke(app, ["plan", str(tmp_path / "none.mission")])
    assert result.exit_code == 2
    assert "Traceback" not in result.output


def test_compile_prints_facts_and_modules(tmp_path: Path) -> None:
    result = runner.invoke(app, ["compile", str(_mission(tmp_path)), "--strategy", "unaware"])
    assert result.exit_code == 0, result.output
    assert "uav(u1)." in result.stdout
    assert "unaware.lp" in result.stdout and "network.lp" not in result.stdout


def test_compile_writes_a_runnable_directory(tmp_path: Path) -> None:
    out = tmp_path / "asp"
    result = runner.invoke(app, ["compile", str(_mission(tmp_path)), "-o", str(out)])
    assert result.exit_code == 0, result.output
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(
        ["instance.lp", "motion.lp", "network.lp", "pictures.lp", "aware.lp", "planning.lp"]
        + ["README.txt"]
    )
    assert f"clingo {out}/instance.lp" in (out / "README.txt").read_text()


def test_compile_rejects_strategy_all(tmp_path: Path) -> None:
    result = runner.invoke(app, ["compile", str(_mission(tmp_path)), "--strategy", "all"])
    assert result.exit_code == 2


def _clingo_optimum(output: str) -> tuple[int, ...]:
    """The final ``Optimization : a b c`` line of clingo's summary, after ``OPTIMUM FOUND``."""
    assert "OPTIMUM FOUND" in output, output[-2000:]
    summary = [line for line in output.splitlines() if line.startswith("Optimization :")]
    assert summary, output[-2000:]
    return tuple(int(v) for v in summary[-1].split(":", 1)[1].split())


def test_plain_clingo_on_compiled_output_finds_the_planners_optimum(tmp_path: Path) -> None:
    """``uavdsl compile -o`` + the real ``clingo`` executable (docs/asp.md) = ``plan_mission``."""
    clingo = shutil.which("clingo")
    if clingo is None:
        pytest.skip(
            "the clingo executable is not on PATH (the pip package has no incremental "
            "mode); install it, e.g. `apt-get install gringo` on Debian, to run this test"
        )
    from uavdsl.checks.files import load_checked
    from uavdsl.solve import plan_mission

    source = Path(__file__).resolve().parents[2] / "missions" / "relay_failure.mission"
    for mission_file in (_mission(tmp_path), source):
        out = tmp_path / f"out-{mission_file.stem}"
        result = runner.invoke(app, ["compile", str(mission_file), "-o", str(out)])
        assert result.exit_code == 0, result.output
        command = (out / "README.txt").read_text(encoding="utf-8")
        files = [str(out / "instance.lp")] + sorted(
            str(p) for p in out.glob("*.lp") if p.name != "instance.lp"
        )
        assert all(Path(f).name in command for f in files)
        run = subprocess.run(
            [clingo, *files], capture_output=True, text=True, timeout=120, check=False
        )
        assert run.returncode in (10, 30), run.stderr  # clingo: 10 SAT, 30 SAT + optimum
        mission = load_checked(mission_file)
        planned = plan_mission(mission, "aware")
        assert planned.optimal
        assert _clingo_optimum(run.stdout) == planned.stats.cost
        metrics = planned.plan.metrics
        # clingo prints the objectives by priority: the mission's objectives line.
        by_priority = tuple(getattr(metrics, objective) for objective in mission.objectives)
        assert planned.stats.cost[:2] == by_priority
