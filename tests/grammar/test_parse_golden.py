"""Golden parse tests: each ``golden/*.mission`` parses to the AST in its ``.txt`` twin.

The expected text is the compact dump of :mod:`tests.grammar.astdump` (every
node with its span). Regenerate with ``UAVDSL_UPDATE_GOLDEN=1 python -m pytest
tests/grammar/test_parse_golden.py`` and review the diff before committing.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import get_args

import pytest

from tests.grammar.astdump import dump_statements
from uavdsl.grammar.ast import EVENT_KINDS, Statement
from uavdsl.grammar.parser import parse

GOLDEN = Path(__file__).parent / "golden"
UPDATE = os.environ.get("UAVDSL_UPDATE_GOLDEN") == "1"


def _missions() -> list[Path]:
    return sorted(GOLDEN.glob("*.mission"))


def test_there_is_a_golden_file_per_statement_kind() -> None:
    dumped = "\n".join(
        dump_statements(parse(p.read_bytes().decode("utf-8"), p.name).statements)
        for p in _missions()
    )
    for kind in (t.__name__ for t in get_args(Statement)):
        assert f"\n{kind}@" in "\n" + dumped, kind
    for event in EVENT_KINDS:
        assert f"kind='{event}'" in dumped, event


@pytest.mark.parametrize("mission", _missions(), ids=lambda p: p.stem)
def test_golden_parse(mission: Path) -> None:
    # Bytes, not text mode: the CRLF golden file must reach the parser unchanged.
    text = mission.read_bytes().decode("utf-8")
    actual = dump_statements(parse(text, mission.name).statements) + "\n"
    expected_file = mission.with_suffix(".txt")
    if UPDATE:
        expected_file.write_text(actual, encoding="utf-8")
    assert expected_file.exists(), f"no golden file; run with UAVDSL_UPDATE_GOLDEN=1: {mission}"
    assert actual == expected_file.read_text(encoding="utf-8")
