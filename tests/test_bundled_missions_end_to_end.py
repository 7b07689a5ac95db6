"""Every bundled mission, end to end through the CLI: plan (proven optimal) -> check -> simulate."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from uavdsl.cli import app

MISSIONS = sorted((Path(__file__).resolve().parents[1] / "missions").glob("*.mission"))
runner = CliRunner()


def test_the_bundled_missions_are_there() -> None:
    assert len(MISSIONS) >= 5
    assert "relay_failure" in {m.stem for m in MISSIONS}


@pytest.mark.parametrize("mission", MISSIONS, ids=lambda p: p.stem)
def test_a_bundled_mission_plans_optimally_checks_and_succeeds_in_simulation(
    mission: Path, tmp_path: Path
) -> None:
    plan_file = tmp_path / "plan.json"
    planned = runner.invoke(app, ["plan", str(mission), "-o", str(plan_file)])
    assert planned.exit_code == 0, planned.output
    plan = json.loads(plan_file.read_text(encoding="utf-8"))
    assert plan["optimal"] is True
    assert plan["metrics"]["success"] is True

    checked = runner.invoke(app, ["check", str(mission), str(plan_file), "--format", "json"])
    assert checked.exit_code == 0, checked.output
    assert json.loads(checked.stdout)["valid"] is True

    simulated = runner.invoke(
        app, ["simulate", str(mission), "--plan", str(plan_file), "--format", "json"]
    )
    assert simulated.exit_code == 0, simulated.output
    assert json.loads(simulated.stdout)["success"] is True
