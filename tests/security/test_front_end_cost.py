"""Issue 14, defect 6: front-end cost within the documented limits.

An 8 MiB description string took 15 s and 2.6 GB (the string regex kept a
backtracking frame per character); four included files of 800k statements
took 126 s (the statement limit was checked after loading every file, and
256 includes of 8 MiB each were allowed); 5000 overlapping ``waypoints``
lines took 83 s; text diagnostics re-split the source for each diagnostic
and were uncapped (300k errors gave 360 MB of SARIF). Limits are now
cumulative and checked while loading, lattices count the points they
generate, the text renderer splits each source once, and every format shows
at most ``MAX_DIAGNOSTICS_PER_FILE`` per file and counts the rest.

These tests measure work, never wall-clock time: bytes allocated, files read,
source splits, diagnostics shown.
"""

from __future__ import annotations

import json
import tracemalloc
from pathlib import Path

import pytest

from tests.security.conftest import SMALL
from uavdsl import limits
from uavdsl.checks import formats
from uavdsl.checks.files import analyze
from uavdsl.diagnostics import Diagnostic, Span
from uavdsl.grammar.loader import load, load_text


def test_a_long_description_is_lexed_in_constant_extra_memory() -> None:
    text = SMALL.replace("mission m\n", 'mission m "' + "d" * 2_000_000 + '"\n')
    tracemalloc.start()
    try:
        loaded = load_text(text, "long.mission")
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert loaded.ok, loaded.diagnostics
    assert peak < 40 * len(text) // 10, peak  # the old pattern: about 150 bytes per character


def _project(tmp: Path, files: int, statements: int) -> Path:
    """A root mission including ``files`` fragments of ``statements`` relays each."""
    for f in range(files):
        body = "".join(f"relay r{f}_{i} at (0, {i + 1})\n" for i in range(statements))
        (tmp / f"part{f}.mission").write_text(body, encoding="utf-8")
    includes = "".join(f'include "part{f}.mission"\n' for f in range(files))
    root = tmp / "m.mission"
    root.write_text(SMALL + includes, encoding="utf-8")
    return root


def test_the_statement_limit_stops_loading_further_includes(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(limits, "MAX_STATEMENTS", 20)
    loaded = load(_project(tmp_path, files=4, statements=15))
    read = sorted(name for name in loaded.sources if name != str(tmp_path / "m.mission"))
    assert len(read) == 1, read  # root (7 + 4 includes) + part0 (15) pass 20: no more files
    (stop,) = [d for d in loaded.diagnostics if d.code == "E023"]
    assert "more than 20 statements" in stop.message and stop.span.line == 9


def test_the_total_size_of_a_missions_files_is_bounded(tmp_path: Path, monkeypatch) -> None:
    root = _project(tmp_path, files=4, statements=30)
    part = (tmp_path / "part0.mission").stat().st_size
    monkeypatch.setattr(limits, "MAX_TOTAL_BYTES", root.stat().st_size + 2 * part + 10)
    loaded = load(root)
    assert len(loaded.sources) == 3  # the root and two parts; the third would pass the limit
    refused = [d for d in loaded.diagnostics if d.code == "E004"]
    assert [d.span.line for d in refused] == [10, 11]
    assert all("MAX_TOTAL_BYTES" in d.message for d in refused)


def test_overlapping_lattices_are_bounded_by_the_points_they_generate(
    tmp_path: Path, monkeypatch
) -> None:
    monkeypatch.setattr(limits, "MAX_LATTICE_POINTS", 10_000)
    lines = "".join(f"waypoints from ({i}, 0) to ({i + 60}, 60) step 1\n" for i in range(10))
    path = tmp_path / "m.mission"
    path.write_text(SMALL + lines, encoding="utf-8")
    report = analyze([str(path)])
    (e601,) = [d for d in report.diagnostics if d.code == "E601"]
    assert "MAX_LATTICE_POINTS" in e601.message and e601.span.line == 10  # 3 x 3721 > 10 000


class _CountingSource(str):
    splits = 0

    def split(self, *args, **kwargs):  # type: ignore[override]
        type(self).splits += 1
        return super().split(*args, **kwargs)


def _errors(file: str, count: int) -> list[Diagnostic]:
    return [
        Diagnostic("E101", f"error {i}", Span(file, i % 50 + 1, 1, i % 50 + 1, 2))
        for i in range(count)
    ]


def test_text_diagnostics_split_each_source_once() -> None:
    source = _CountingSource("".join(f"line {i}\n" for i in range(60)))
    _CountingSource.splits = 0
    formats.text(_errors("a.mission", 150), {"a.mission": source})
    assert _CountingSource.splits == 1


@pytest.mark.parametrize("fmt", formats.FORMATS)
def test_every_format_caps_diagnostics_per_file(fmt: str) -> None:
    cap = limits.MAX_DIAGNOSTICS_PER_FILE
    diagnostics = _errors("a.mission", cap + 123) + _errors("b.mission", 3)
    out = formats.RENDERERS[fmt](diagnostics, {})
    assert "123 more diagnostics in this file not shown (123 errors)" in out
    if fmt == "json":
        items = json.loads(out)
        assert len(items) == cap + 1 + 3
        assert [d["code"] for d in items].index("E910") == cap
    if fmt == "text":
        assert out.count(": E101 ") == cap + 3
