"""Mutated missions never crash the checks: every outcome is a mission or located errors."""

from __future__ import annotations

import re
from pathlib import Path

from hypothesis import given, settings

from tests.checks.mangle import mangled
from uavdsl.checks.lint import lint
from uavdsl.checks.resolve import check
from uavdsl.grammar.loader import load_text

MISSIONS = Path(__file__).resolve().parents[2] / "missions"


def _inlined(path: Path) -> str:
    """The mission's text with each ``include`` line replaced by the included text."""
    return re.sub(
        r'^include "([^"]+)"$',
        lambda m: (path.parent / m.group(1)).read_text(encoding="utf-8"),
        path.read_text(encoding="utf-8"),
        flags=re.M,
    )


SOURCES = [_inlined(p) for p in sorted(MISSIONS.glob("*.mission"))]


def test_the_inlined_sources_are_valid_missions() -> None:
    assert len(SOURCES) >= 5
    for text in SOURCES:
        assert check(load_text(text, "m.mission")).mission is not None


@settings(max_examples=150, deadline=None)
@given(mangled(SOURCES))
def test_a_mutated_mission_gives_a_mission_or_located_errors(text: str) -> None:
    result = check(load_text(text, "m.mission"))
    has_errors = any(d.is_error for d in result.diagnostics)
    assert (result.mission is None) == has_errors
    diags = list(result.diagnostics)
    if result.mission is not None:
        diags += lint(result.mission)
    n_lines = text.count("\n") + 1
    for d in diags:
        assert d.span.file == "m.mission"
        assert 1 <= d.span.line <= n_lines and d.span.column >= 1
        assert (d.span.end_line, d.span.end_column) >= (d.span.line, d.span.column)
