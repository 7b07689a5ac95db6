"""docs/api.md tells the truth: its examples run, in order, and print what the page says."""

from __future__ import annotations

import contextlib
import doctest
import io
import re
from pathlib import Path

import uavdsl.api

ROOT = Path(__file__).resolve().parents[2]
PAGE = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
PYTHON = re.compile(r"```python\n(.*?)```", re.S)


def test_the_api_page_s_examples_run_in_order(monkeypatch) -> None:
    monkeypatch.chdir(ROOT)
    blocks = PYTHON.findall(PAGE)
    assert len(blocks) >= 8, "the page shows load, check, plan, simulate and render"
    namespace: dict[str, object] = {}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        for block in blocks:
            exec(compile(block, "docs/api.md", "exec"), namespace)  # noqa: S102
    printed = out.getvalue()
    assert "bridge ('u1', 'u2') ('t1',)" in printed
    assert "broken.mission:3:6: E010 expected `range`, found name `rang`" in printed
    assert "raise the horizon to at least" in printed  # NoPlan's suggestion
    assert re.search(r"^aware True \d+ \d+$", printed, re.M)  # the sweep's rows
    assert "\n1 True\n" in printed  # a budget of one conflict: still reproducible


def test_every_api_function_is_on_the_page() -> None:
    for name in uavdsl.api.__all__:
        assert f"`{name}(" in PAGE, name


def test_the_api_module_s_docstring_example_runs(monkeypatch) -> None:
    monkeypatch.chdir(ROOT)
    failures, tried = doctest.testmod(uavdsl.api, verbose=False)
    assert tried > 0 and failures == 0
