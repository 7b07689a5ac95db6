"""Issue 14, defect 9: option values outside their range.

``--seed 4294967296`` was a ``RuntimeError`` traceback from clingo;
``--time-limit inf`` or ``1e10`` gave "no plan within the time limit of inf
s"; ``render --time-limit -5`` and ``nan`` were accepted. Every range is now
checked by :mod:`uavdsl.cli.options` before any work: one ``E909`` line, exit 2.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.security.conftest import run
from uavdsl import limits

BAD_SEEDS = ["4294967296", "-1", str(10**30)]
BAD_LIMITS = ["inf", "-inf", "nan", "1e10", "0", "-5", str(limits.MAX_TIME_LIMIT + 1)]


def _commands(m: Path, tmp: Path) -> dict[str, list[str | Path]]:
    return {
        "plan": ["plan", m],
        "simulate": ["simulate", m],
        "render": ["render", m, "--simulate", "-o", tmp / "r.html"],
    }


@pytest.mark.parametrize("value", BAD_SEEDS)
@pytest.mark.parametrize("command", ["simulate", "render"])
def test_a_seed_out_of_range_is_e909(mission: Path, tmp_path: Path, command: str, value: str):
    result = run(*_commands(mission, tmp_path)[command], "--seed", value, codes=(2,))
    assert result.stderr.startswith(
        "uavdsl: error: E909 --seed must be an integer in 0..4294967295"
    )
    assert result.stderr.count("\n") == 1


@pytest.mark.parametrize("value", BAD_LIMITS)
@pytest.mark.parametrize("command", ["plan", "simulate", "render"])
def test_a_time_limit_out_of_range_is_e909(
    mission: Path, tmp_path: Path, command: str, value: str
) -> None:
    result = run(*_commands(mission, tmp_path)[command], "--time-limit", value, codes=(2,))
    assert "E909 --time-limit must be a number of seconds in (0, 86400]" in result.stderr
    assert not (tmp_path / "r.html").exists()


@pytest.mark.parametrize("value", ["-1", str(limits.MAX_HORIZON + 1), str(10**20)])
def test_a_step_out_of_range_is_e909(mission: Path, tmp_path: Path, value: str) -> None:
    result = run("render", mission, "--strategy", "aware", "--step", value, codes=(2,))
    assert "E909 --step must be an integer in 0..1000" in result.stderr


@pytest.mark.parametrize("value", ["0", "-5", str(limits.MAX_BUDGET + 1), str(10**20)])
@pytest.mark.parametrize("command", ["simulate", "evaluate"])
def test_an_agents_budget_out_of_range_is_e909(
    mission: Path, tmp_path: Path, command: str, value: str
) -> None:
    results = tmp_path / "r.csv"
    args = {"simulate": ["simulate", mission], "evaluate": ["evaluate", mission, "-o", results]}
    result = run(*args[command], "--budget", value, codes=(2,))
    assert "E909 --budget must be a number of conflicts in 1..1000000000" in result.stderr
    assert not results.exists()


def test_values_in_range_still_work(mission: Path, tmp_path: Path) -> None:
    run("simulate", mission, "--seed", str(limits.MAX_SEED), "--time-limit", "5", codes=(0,))
    run("plan", mission, "--time-limit", "0.5", codes=(0,))
