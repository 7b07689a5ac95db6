"""Mutated missions never crash the checks: every outcome is a mission or located errors."""

from __future__ import annotations

import re
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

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
NAMES = ["hb", "r1", "r5", "t1", "t2", "u1", "u2", "w1", "east", "zz", "length"]
NUMBERS = ["0", "-1", "3", "7", "50", "51", "999999", "1000001", "-1000001"]


@st.composite
def mutated(draw) -> str:
    lines = draw(st.sampled_from(SOURCES)).splitlines()
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(["drop", "copy", "swap", "name", "number"]))
        if op == "drop":
            del lines[i]
        elif op == "copy":
            lines.insert(draw(st.integers(0, len(lines))), lines[i])
        elif op == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        else:
            pattern = r"\b[a-z_][a-z0-9_]*\d\b|\bhb\b" if op == "name" else r"-?\b\d+\b"
            value = draw(st.sampled_from(NAMES if op == "name" else NUMBERS))
            lines[i] = re.sub(pattern, value, lines[i], count=1)
        if not lines:
            lines = ["mission m"]
    return "\n".join(lines) + "\n"


def test_the_inlined_sources_are_valid_missions() -> None:
    assert len(SOURCES) >= 5
    for text in SOURCES:
        assert check(load_text(text, "m.mission")).mission is not None


@settings(max_examples=150, deadline=None)
@given(mutated())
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
