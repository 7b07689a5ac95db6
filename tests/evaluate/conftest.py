"""A small generated suite and its rows, computed once per session (the evaluation is CPU-heavy)."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.support.evaluate_tasks import REASONING_LIMIT
from uavdsl.cli.root import app
from uavdsl.evaluate.engines import run_inline
from uavdsl.evaluate.evaluation import build_runs, evaluate, load_suite
from uavdsl.evaluate.runs import RunSpec
from uavdsl.evaluate.store import ResultsStore

SUITE_ARGS = [
    "--count", "3", "--seed", "3", "--size", "9,9", "--uavs", "1..2",
    "--targets", "1..2", "--failures", "0..1",
]  # fmt: skip
"""Three small missions (about a second of CPU each for all six arms)."""


@pytest.fixture(scope="session")
def suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("suite") / "suite"
    result = CliRunner().invoke(app, ["generate", "-o", str(out), *SUITE_ARGS])
    assert result.exit_code == 0, result.output
    return out


@pytest.fixture(scope="session")
def runs(suite: Path) -> list[RunSpec]:
    return build_runs(
        load_suite([suite]),
        strategies=["aware", "optimistic", "unaware"],
        seeds=[0],
        replans=[True, False],
        network="ideal",
        time_limit=30.0,
        reasoning_limit=REASONING_LIMIT,
    )


@pytest.fixture(scope="session")
def reference_rows(runs: list[RunSpec], tmp_path_factory: pytest.TempPathFactory) -> list[dict]:
    """The rows computed in this process, one run after the other: what every engine must give."""
    store = ResultsStore(tmp_path_factory.mktemp("reference") / "runs.jsonl")
    outcome = evaluate(runs, run_inline, store)
    store.close()
    assert outcome.complete
    return outcome.rows
