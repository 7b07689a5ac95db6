"""Engines: local processes and a real Dask cluster give the same rows; resume; dead workers."""

from __future__ import annotations

import dataclasses
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.support.evaluate_tasks import CRASH_SEED, LIMITS, always_crash, crash_on_seed
from uavdsl.cli.root import app
from uavdsl.evaluate.engines import EngineError, run_dask, run_local
from uavdsl.evaluate.evaluation import evaluate
from uavdsl.evaluate.runs import RunSpec, without_timing
from uavdsl.evaluate.store import ResultsStore, default_store_path
from uavdsl.evaluate.tables import read_rows

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[2]


def _plain(rows: list[dict]) -> list[dict]:
    return [without_timing(r) for r in rows]


def test_local_processes_give_the_reference_rows_in_task_order(
    runs: list[RunSpec], reference_rows: list[dict], tmp_path: Path
) -> None:
    outcome = evaluate(runs, lambda t: run_local(t, 2), ResultsStore(tmp_path / "s.jsonl"))
    assert outcome.complete and outcome.computed == len(runs)
    assert _plain(outcome.rows) == _plain(reference_rows)


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("distributed")  # the `eval` extra; CI installs it
    with (
        distributed.LocalCluster(
            n_workers=1,
            threads_per_worker=1,
            processes=False,
            dashboard_address=None,
            protocol="tcp",
            host="127.0.0.1",
        ) as c,
        distributed.Client(c) as client,
    ):
        yield c, client


def test_a_dask_cluster_gives_the_same_rows_as_local_processes(
    cluster, runs: list[RunSpec], reference_rows: list[dict], tmp_path: Path
) -> None:
    _, client = cluster
    outcome = evaluate(runs, lambda t: run_dask(t, client), ResultsStore(tmp_path / "s.jsonl"))
    assert outcome.complete
    assert _plain(outcome.rows) == _plain(reference_rows)


def test_the_command_line_on_a_scheduler_writes_the_bytes_of_a_local_run(
    cluster, suite: Path, tmp_path: Path
) -> None:
    c, _ = cluster
    args = ["evaluate", str(suite), "--seeds", "0..0", "--strategies", "aware", "--no-timing"]
    args += LIMITS
    local = runner.invoke(app, [*args, "-o", str(tmp_path / "local.csv"), "--workers", "1"])
    dask = runner.invoke(
        app, [*args, "-o", str(tmp_path / "dask.csv"), "--scheduler", c.scheduler_address]
    )
    assert local.exit_code == 0 and dask.exit_code == 0, dask.output
    assert (tmp_path / "local.csv").read_bytes() == (tmp_path / "dask.csv").read_bytes()


def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_a_scheduler_that_does_not_answer_is_a_clear_error_that_keeps_the_finished_rows(
    suite: Path, tmp_path: Path, reference_rows: list[dict]
) -> None:
    pytest.importorskip("distributed")
    out = tmp_path / "results.csv"
    base = ["evaluate", str(suite), "--strategies", "aware", "-o", str(out), *LIMITS]
    first = runner.invoke(app, [*base, "--seeds", "0..0", "--replan", "on", "--workers", "1"])
    assert first.exit_code == 0, first.output
    address = f"tcp://127.0.0.1:{_closed_port()}"
    result = runner.invoke(
        app, [*base, "--seeds", "0..1", "--scheduler", address, "--connect-timeout", "1"]
    )
    assert result.exit_code == 2
    assert f"cannot reach the Dask scheduler at {address}" in result.output
    assert "3 finished runs are kept" in result.output
    assert len(read_rows(out)) == 3 and len(ResultsStore(default_store_path(out)).rows) == 3


def test_with_dask_missing_the_error_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "distributed", None)
    with pytest.raises(EngineError, match=r"pip install 'uavdsl\[eval\]'"):
        list(run_dask([], "tcp://127.0.0.1:1"))


def test_a_worker_that_dies_costs_its_run_never_the_evaluation(
    runs: list[RunSpec], reference_rows: list[dict], tmp_path: Path
) -> None:
    victim = dataclasses.replace(runs[0], seed=CRASH_SEED)
    tasks = [runs[1], victim, runs[2], runs[3]]
    store = ResultsStore(tmp_path / "s.jsonl")
    outcome = evaluate(tasks, lambda t: run_local(t, 1, crash_on_seed), store)
    assert outcome.complete
    died = outcome.rows[1]
    assert died["status"] == "worker-died" and died["success"] is False
    assert "exited (code 9)" in died["error"]
    assert _plain([outcome.rows[i] for i in (0, 2, 3)]) == _plain(reference_rows[1:4])
    # The dead worker's run is not kept: a rerun tries it again.
    assert victim.key not in ResultsStore(tmp_path / "s.jsonl")


def test_resume_after_a_killed_evaluation_gives_the_rows_of_an_uninterrupted_one(
    suite: Path, tmp_path: Path, reference_rows: list[dict]
) -> None:
    out = tmp_path / "results.csv"
    store = default_store_path(out)
    command = [sys.executable, "-m", "uavdsl", "evaluate", str(suite), "--seeds", "0..0"]
    command += ["--workers", "1", "-o", str(out), *LIMITS]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen(
        command, cwd=ROOT, env=env, start_new_session=True,
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if store.exists() and len(store.read_text(encoding="utf-8").splitlines()) >= 1 + 4:
                break
            time.sleep(0.05)
        assert proc.poll() is None, "the evaluation ended before it could be killed"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the evaluation and its workers, mid-run
        proc.wait()
    kept = len(ResultsStore(store).rows)
    assert 4 <= kept < len(reference_rows)
    result = runner.invoke(app, command[3:])
    assert result.exit_code == 0, result.output
    assert f"{kept} from" in result.output
    assert _plain(read_rows(out)) == _plain(reference_rows)


def test_workers_that_keep_dying_stop_the_evaluation_instead_of_failing_every_run(
    runs: list[RunSpec], tmp_path: Path
) -> None:
    tasks = [dataclasses.replace(runs[0], seed=100 + i) for i in range(12)]
    with pytest.raises(EngineError, match="worker processes in a row died"):
        evaluate(tasks, lambda t: run_local(t, 1, always_crash), ResultsStore(tmp_path / "s"))
