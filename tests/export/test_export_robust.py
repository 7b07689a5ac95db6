"""No mangled geo-referenced mission makes `uavdsl export` crash: a located error or a file."""

from __future__ import annotations

import json
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from typer.testing import CliRunner

from tests.checks.mangle import mangled
from tests.export.conftest import PATHS, RENDEZVOUS
from uavdsl.cli import app

runner = CliRunner()
PLAN = {
    "format": "uavdsl-plan/1",
    "mission": "rendezvous",
    "strategy": "aware",
    "optimal": True,
    "uavs": {
        u: {
            "start": list(p[0]),
            "actions": [
                {"step": s, "action": "move", "to": list(p[s + 1])} for s in range(len(p) - 1)
            ],
        }
        for u, p in PATHS.items()
    },
}


@settings(
    max_examples=60,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(text=mangled([RENDEZVOUS]))
def test_a_mangled_mission_exports_or_says_why(text: str, tmp_path: Path) -> None:
    (tmp_path / "m.mission").write_text(text, encoding="utf-8")
    (tmp_path / "plan.json").write_text(json.dumps(PLAN), encoding="utf-8")
    args = ["export", str(tmp_path / "m.mission"), "--plan", str(tmp_path / "plan.json")]
    result = runner.invoke(app, [*args, "--format", "geojson", "-o", "-"])
    output = result.stdout + result.stderr
    assert result.exception is None or isinstance(result.exception, SystemExit), output
    assert "Traceback" not in output
    assert result.exit_code in (0, 2), output
    if result.exit_code == 0:
        assert json.loads(result.stdout)["type"] == "FeatureCollection"
    else:
        assert ": E" in result.stderr  # a located diagnostic with its code
