"""Helpers of the hardening tests: a small mission on disk and a CLI run that never tracebacks.

Each test module of this directory reproduces one defect of the adversarial
probe (issue 14) and checks that it now ends in a located, coded diagnostic
or a correct result. :func:`run` is the one way they invoke the command line:
it fails the test on a traceback, on the internal-error handler, or on an
exit code other than the expected ones.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import pytest
from typer.testing import CliRunner, Result

from uavdsl.cli.root import app

SMALL = """\
mission m
radio range 7
move range 3
horizon 8
base hb at (0, 0)
target t1 at (3, 0)
uav u1 at hb
"""
"""A mission that plans in milliseconds: u1 flies to t1, which is in radio range of hb."""

runner = CliRunner()


def run(*args: str | Path, codes: Iterable[int] = (0, 1, 2)) -> Result:
    """Run ``uavdsl ARGS``; the exit code must be one of ``codes`` and nothing may crash."""
    result = runner.invoke(app, [str(a) for a in args])
    output = result.stdout + result.stderr
    assert result.exception is None or isinstance(result.exception, SystemExit), output + repr(
        result.exception
    )
    assert "Traceback" not in output, output
    assert "internal error" not in output, output
    assert result.exit_code in tuple(codes), (result.exit_code, output)
    return result


@pytest.fixture
def mission(tmp_path: Path) -> Path:
    """:data:`SMALL` as ``m.mission`` in a fresh directory."""
    path = tmp_path / "m.mission"
    path.write_text(SMALL, encoding="utf-8")
    return path
