"""MissionLexer behaves exactly like Lark's contextual lexer, only faster.

The friendly error messages depend on which exception the lexer raises, where,
and in which parser state, so the comparison is made on the raw outcome of a
parse by two parsers that differ only in their lexer: the statements built, or
the exception with its token, position, parser depth and acceptable terminals.
Inputs: the bundled missions and golden snippets, hand-picked edge cases of
the lexical rules, and random mutations of valid missions.
"""

from __future__ import annotations

import functools
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from lark import Lark, UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from uavdsl import limits
from uavdsl.grammar.lexer import MissionLexer
from uavdsl.grammar.syntax import TokenProblem, build_parser, mission_parser

ROOT = Path(__file__).resolve().parents[2]
SAMPLES = tuple(
    p.read_text(encoding="utf-8")
    for p in sorted(
        [
            *(ROOT / "missions").rglob("*.mission"),
            *(ROOT / "tests/grammar/golden").glob("*.mission"),
        ]
    )
)

EDGE_CASES = (
    "",
    "   ",
    "# only a comment",
    "mission m  # trailing comment, no newline",
    "mission m\n\n   \n# c\n\t\nhorizon 5\n",
    "mission m\r\nhorizon 5\r\n",
    "mission m\rhorizon 5",
    "link a--b",
    "link a --b",
    "link a -- -5",
    "link (1, 2)--(3,4)",
    "link a - b",
    "link a --- b",
    "base b at (--5, 1)",
    "base b at (-5, -0)",
    "base b at (1,\n 2)",
    "base b at (1\n, 2)",
    "at step 1: fail a,\n b",
    "at step 1: fail a,",
    "horizon 5 6",
    "horizon 9abc",
    "base 9abc at (0, 0)",
    "relay relay at (0, 0)",
    "relayx at (0, 0)",
    "linkw1 -- w2",
    'mission m\n"desc"\n"again"',
    'mission m "a \\" b \\\\"',
    'include "unterminated',
    'include "a"b"',
    "horizon " + "9" * (limits.MAX_INT_DIGITS + 1),
    "horizon 5 " + "9" * (limits.MAX_INT_DIGITS + 1),
    "mission m (" + "9" * (limits.MAX_INT_DIGITS + 1),
    "base " + "n" * (limits.MAX_NAME_LENGTH + 1) + " at (0, 0)",
    "base b at (0, 0) " + "n" * (limits.MAX_NAME_LENGTH + 1),
    "base b at (0 0)",
    "base b at (0, 0",
    "base b at (0, 0\nhorizon 5",
    "mission m;",
    "radio range = 7",
    "mission é",
    "mission m\x0bhorizon 5",
    "mission m\fhorizon\t5\f",
    "mission m\n" + "          " * 40 + "!",
    "((((((",
    "))))",
    ",,,,",
    "::",
    "at step 1: divert u to (0, 0) (1, 1)",
    "at step 1 fail a",
    "\ufeffmission m",
    "origin 47.397742, -8.5",
    "origin 47 .39, 8",
    "origin 47., 8",
    "origin .5, 8",
    "origin -0.5,\n 1.25",
    "horizon 4.5",
    "base b at (1.5, 2)",
    "cell 25m",
    "cell 25 m m",
    "step duration 2.5 s",
    "waypoints from (0, 0) to (3, 3) step 3.0",
    "origin 1." + "0" * (limits.MAX_INT_DIGITS + 1) + ", 2",
)


@functools.cache
def reference() -> Lark:
    """The same parser on Lark's own contextual lexer."""
    return build_parser("contextual")


def outcome(parser: Lark, text: str) -> tuple:
    """What a parse produced, in terms that do not depend on Lark's state numbering."""
    parser.options.transformer.path = "t.mission"  # the file name put in the spans
    try:
        return ("ok", parser.parse(text))
    except TokenProblem as problem:
        t = problem.token
        return ("token-problem", problem.code, t.type, t.value, t.line, t.column, t.end_column)
    except UnexpectedCharacters as error:
        return ("characters", error.line, error.column, error.pos_in_stream, error.char)
    except UnexpectedToken as error:
        t = error.token
        return (
            "token",
            t.type,
            t.value,
            t.line,
            t.column,
            t.end_line,
            t.end_column,
            len(error.state.state_stack),
            frozenset(error.accepts),
        )
    except UnexpectedInput as error:  # pragma: no cover - LALR raises only the two above
        return ("other", type(error).__name__)


def assert_same(text: str) -> None:
    assert outcome(mission_parser(), text) == outcome(reference(), text), repr(text)


def test_the_production_parser_uses_mission_lexer() -> None:
    assert mission_parser().options.lexer is MissionLexer


@pytest.mark.parametrize("text", EDGE_CASES, ids=range(len(EDGE_CASES)))
def test_edge_cases_lex_as_lark_would(text: str) -> None:
    assert_same(text)


def test_bundled_and_golden_missions_lex_as_lark_would() -> None:
    assert SAMPLES
    for text in SAMPLES:
        assert_same(text)


def test_every_character_after_every_statement_start_lexes_as_lark_would() -> None:
    # One character of every kind in every position of a small statement: the
    # state-by-state behaviour (what is acceptable where) is exercised whole.
    statement = "base b1 at (1, -2)"
    for char in 'a_0-(),:"#\n\r\t \f\\é!=':
        for i in range(len(statement) + 1):
            assert_same(statement[:i] + char + statement[i:])


def test_no_two_terminals_start_the_same_text() -> None:
    # MissionLexer tries all terminals where the contextual lexer tries only the
    # state's; both agree because no two terminals match at one position (keywords
    # aside, which NAME matches and a lookup types). Checked on every short text.
    parser = mission_parser()
    patterns = {
        t.name: re.compile(t.pattern.to_regexp())
        for t in parser.terminals
        if t.pattern.type == "re" or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", t.pattern.value)
    }
    alphabet = 'a_09-(),:"#\n\r\t \f\\.'
    texts = [a + b for a in alphabet for b in alphabet]
    for text in texts:
        matching = sorted(name for name, regex in patterns.items() if regex.match(text))
        assert len(matching) <= 1, (text, matching)


_SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
_PIECES = list('()#,:-"\n\r\t \\=;é0123456789x.') + [
    "--",
    "at",
    "step",
    "relay",
    "9" * 25,
    ".5",
    "origin 1.5, 2",
]


@st.composite
def mutated(draw: st.DrawFn) -> str:
    text = draw(st.sampled_from(SAMPLES))
    lines = text.splitlines(keepends=True)
    start = draw(st.integers(0, max(0, len(lines) - 1)))
    text = "".join(lines[start : start + 12])
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(text)))
        operation = draw(st.sampled_from(["delete", "insert", "duplicate"]))
        if operation == "delete":
            text = text[:i] + text[i + draw(st.integers(1, 6)) :]
        elif operation == "insert":
            text = text[:i] + draw(st.sampled_from(_PIECES)) + text[i:]
        else:
            text = text[:i] + text[i : i + 6] + text[i:]
    return text


@_SETTINGS
@given(mutated())
def test_mutated_missions_lex_as_lark_would(text: str) -> None:
    assert_same(text)
