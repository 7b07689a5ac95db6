"""Issue 14, defect 2: devices and FIFOs given as plan or trace files.

``check M /dev/zero`` grew to 7 GB in 20 s, ``render M --trace /dev/zero`` to
19 GB, and a FIFO hung forever. Plan and trace files are now read only when
they are regular files (a symbolic link is followed, then judged), and at most
the limit + 1 bytes are read: each case is one located ``E901``/``E903``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.security.conftest import run
from tests.security.documents import plan_readers, trace_readers
from uavdsl import documents, limits

ROOT = Path(__file__).resolve().parents[2]


def _devices(tmp: Path) -> list[Path]:
    link = tmp / "zero.json"
    link.symlink_to("/dev/zero")
    return [Path("/dev/zero"), link, tmp]


def test_devices_and_directories_are_refused_as_plans(mission: Path, tmp_path: Path) -> None:
    for source in _devices(tmp_path):
        for args in plan_readers(mission, source, tmp_path):
            result = run(*args, codes=(2,))
            assert f"{source}:1:1: E901" in result.stderr, result.stderr
            assert "regular file" in result.stderr or "directory" in result.stderr


def test_devices_and_directories_are_refused_as_traces(mission: Path, tmp_path: Path) -> None:
    for source in _devices(tmp_path):
        for args in trace_readers(mission, source, tmp_path):
            result = run(*args, codes=(2,))
            assert f"{source}:1:1: E903" in result.stderr, result.stderr


@pytest.mark.parametrize("kind", ["plan", "trace"])
def test_a_fifo_is_refused_without_waiting_for_a_writer(
    mission: Path, tmp_path: Path, kind: str
) -> None:
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)
    args = (
        ["check", mission, fifo]
        if kind == "plan"
        else ["render", mission, "--trace", fifo, "-o", tmp_path / "r.html"]
    )
    done = subprocess.run(
        [sys.executable, "-m", "uavdsl", *map(str, args)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=60,  # a hang is the defect; the fix answers at once
    )
    assert done.returncode == 2, done.stderr
    assert "not a regular file" in done.stderr and "Traceback" not in done.stderr


def test_a_file_over_the_limit_is_refused(mission: Path, tmp_path: Path, monkeypatch) -> None:
    big = tmp_path / "big.json"
    big.write_bytes(b" " * 100)
    monkeypatch.setattr(limits, "MAX_PLAN_BYTES", 10)
    result = run("check", mission, big, codes=(2,))
    assert f"{big}:1:1: E901 file too large (100 bytes > 10)" in result.stderr


def test_a_file_that_grows_past_the_limit_after_the_stat_is_refused(
    tmp_path: Path, monkeypatch
) -> None:
    path = tmp_path / "p.json"
    path.write_bytes(b"{}")
    real_stat = os.stat

    def stale_stat(name, *args, **kwargs):  # the size seen before another process appended
        info = real_stat(name, *args, **kwargs)
        if os.fspath(name) == str(path):
            path.write_bytes(b"{" + b" " * 50 + b"}")
        return info

    monkeypatch.setattr(documents.os, "stat", stale_stat)
    with pytest.raises(documents.DocumentError, match="more than 10 bytes"):
        documents.read_text(path, 10)
