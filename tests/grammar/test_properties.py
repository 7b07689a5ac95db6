"""Properties of the front end: arbitrary input never crashes it, and spans are faithful.

- Random text, random bytes, and random mutations of valid missions (characters
  deleted, inserted, duplicated; tokens swapped) make ``parse`` and ``load``
  either succeed or report located diagnostics; nothing else escapes.
- Generated valid missions parse, and the text under each statement's span
  re-parses to the same statement.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uavdsl.diagnostics import Diagnostic, MissionError
from uavdsl.grammar import ast
from uavdsl.grammar.loader import decode_source, load
from uavdsl.grammar.parser import MAX_SYNTAX_ERRORS, parse
from uavdsl.grammar.syntax import KEYWORDS

SETTINGS = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])

CORPUS = (
    Path(__file__).parent / "golden" / "statements_annotated.mission",
    Path(__file__).parent / "golden" / "paper_layout.mission",
    Path(__file__).parent / "golden" / "continuation_lines.mission",
    Path(__file__).parent / "golden" / "events_other.mission",
)
VALID_TEXTS = tuple(p.read_text(encoding="utf-8") for p in CORPUS)
INTERESTING = list("()#,:-\"'\n\r\t \\=;@é0123456789") + ["--", "at", "step", "relay", "\ufeff"]


def _within(d: Diagnostic, text: str) -> bool:
    lines = text.split("\n")
    span = d.span
    return (
        1 <= span.line <= span.end_line <= len(lines) + 1
        and span.column >= 1
        and (span.line, span.column) <= (span.end_line, span.end_column)
    )


def parse_or_diagnose(text: str) -> tuple[ast.MissionFile | None, tuple[Diagnostic, ...]]:
    try:
        return parse(text, "p.mission"), ()
    except MissionError as error:
        # One diagnostic per broken statement (the parser recovers), in the text's order.
        assert 1 <= len(error.diagnostics) <= MAX_SYNTAX_ERRORS
        lines = [d.span.line for d in error.diagnostics]
        assert lines == sorted(lines), (error.diagnostics, text)
        for d in error.diagnostics:
            assert re.fullmatch(r"E0\d\d", d.code)
            assert d.message and _within(d, text), (d, text)
        return None, error.diagnostics


@SETTINGS
@given(st.text(max_size=300))
def test_random_text_never_crashes_the_parser(text: str) -> None:
    parse_or_diagnose(text)


@st.composite
def mutated(draw: st.DrawFn) -> str:
    text = draw(st.sampled_from(VALID_TEXTS))
    for _ in range(draw(st.integers(1, 4))):
        if not text:
            break
        i = draw(st.integers(0, len(text) - 1))
        j = draw(st.integers(i, min(len(text), i + 8)))
        operation = draw(st.sampled_from(["delete", "insert", "duplicate", "swap"]))
        if operation == "delete":
            text = text[:i] + text[j:]
        elif operation == "insert":
            text = text[:i] + draw(st.sampled_from(INTERESTING)) + text[i:]
        elif operation == "duplicate":
            text = text[:j] + text[i:j] + text[j:]
        else:
            tokens = re.split(r"(\s+)", text)
            a = draw(st.integers(0, len(tokens) - 1))
            b = draw(st.integers(0, len(tokens) - 1))
            tokens[a], tokens[b] = tokens[b], tokens[a]
            text = "".join(tokens)
    return text


@SETTINGS
@given(mutated())
def test_mutated_missions_never_crash_the_parser(text: str) -> None:
    parse_or_diagnose(text)


@pytest.fixture(scope="module")
def scratch(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("properties")


@SETTINGS
@given(data=st.one_of(st.binary(max_size=200), mutated().map(str.encode)))
def test_random_bytes_never_crash_the_loader(scratch: Path, data: bytes) -> None:
    path = scratch / "main.mission"
    path.write_bytes(data)
    (scratch / "common.mission").write_bytes(data[::-1])
    loaded = load(path)
    for d in loaded.diagnostics:
        assert re.fullmatch(r"E0\d\d", d.code)
        if d.span.file in loaded.sources:
            assert _within(d, loaded.sources[d.span.file]), d
    text, problem = decode_source(data, "x")
    assert (text is None) <= (problem is not None)


# -- round trip

_WORD = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,8}", fullmatch=True)
NAMES = _WORD.filter(lambda word: word not in KEYWORDS)
INTS = st.integers(-99, 99).map(str)
COORDS = st.builds(
    lambda x, y, a, b: f"({x},{a}{y}{b})",
    INTS,
    INTS,
    st.sampled_from([" ", ""]),
    st.sampled_from(["", " "]),
)
PLACES = st.one_of(NAMES, COORDS)


def _list(names: list[str], breaks: bool) -> str:
    return (",\n  " if breaks else ", ").join(names)


STATEMENTS = st.one_of(
    st.builds(lambda k, n: f"{k} range {n}", st.sampled_from(["radio", "move", "sensing"]), INTS),
    st.builds(lambda n: f"horizon {n}", INTS),
    st.builds(
        lambda k, n, p: f"{k} {n} at {p}",
        st.sampled_from(["base", "relay", "target", "waypoint", "uav"]),
        NAMES,
        PLACES,
    ),
    st.builds(lambda a, b, s: f"waypoints from {a} to {b} step {s}", COORDS, COORDS, INTS),
    st.builds(
        lambda k, a, b: f"{k} {a} -- {b}", st.sampled_from(["link", "nofly"]), PLACES, PLACES
    ),
    st.builds(lambda p: f'include "{p}.mission"', NAMES),
    st.builds(
        lambda ns, br: f"optimize {_list(ns, br)}",
        st.lists(NAMES, min_size=1, max_size=3),
        st.booleans(),
    ),
    st.builds(
        lambda s, k, ns, br: f"at step {s}: {k} {_list(ns, br)}",
        INTS,
        st.sampled_from(["fail", "repair", "abort", "lose"]),
        st.lists(NAMES, min_size=1, max_size=3),
        st.booleans(),
    ),
    st.builds(lambda s, u, p: f"at step {s}: divert {u} to {p}", INTS, NAMES, PLACES),
    st.builds(
        lambda s, k, a, b: f"at step {s}: {k} {a} -- {b}",
        INTS,
        st.sampled_from(["block", "unblock"]),
        PLACES,
        PLACES,
    ),
    st.just("share plans"),
)
COMMENTS = st.sampled_from(["", "  # note", "\t", "   "])


@st.composite
def missions(draw: st.DrawFn) -> str:
    lines = [f"mission {draw(NAMES)}"]
    if draw(st.booleans()):
        lines.append('"a description"')
    for statement in draw(st.lists(STATEMENTS, max_size=8)):
        lines.append(statement + draw(COMMENTS))
        if draw(st.booleans()):
            lines.append(draw(st.sampled_from(["", "# comment", "   "])))
    return "\n".join(lines) + draw(st.sampled_from(["", "\n"]))


def _slice(text: str, span) -> str:
    lines = text.split("\n")
    if span.line == span.end_line:
        return lines[span.line - 1][span.column - 1 : span.end_column - 1]
    parts = [lines[span.line - 1][span.column - 1 :]]
    parts += lines[span.line : span.end_line - 1]
    parts.append(lines[span.end_line - 1][: span.end_column - 1])
    return "\n".join(parts)


def _without_spans(value: object) -> object:
    if isinstance(value, tuple):
        return tuple(_without_spans(v) for v in value)
    if dataclasses.is_dataclass(value):
        return tuple(
            (f.name, _without_spans(getattr(value, f.name)))
            for f in dataclasses.fields(value)
            if f.name != "span"
        )
    return value


@SETTINGS
@given(missions())
def test_statement_spans_cover_text_that_reparses_to_the_same_statement(text: str) -> None:
    statements = parse(text, "p.mission").statements
    for statement in statements:
        piece = _slice(text, statement.span)
        (again,) = parse(piece, "p.mission").statements
        if isinstance(statement, ast.MissionDecl):  # a next-line description is not in the span
            assert again.name.value == statement.name.value
        else:
            assert _without_spans(again) == _without_spans(statement), piece
