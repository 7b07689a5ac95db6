"""The canonical layout: generic spacing rules, comments, blank lines, alignment, idempotence."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from lark.lexer import PatternRE, PatternStr, TerminalDef

from uavdsl.diagnostics import MissionError
from uavdsl.fmt import FormatError, format_source, format_text
from uavdsl.fmt import formatter as formatter_module
from uavdsl.grammar.lexer import LayoutScanner
from uavdsl.grammar.syntax import mission_parser

ROOT = Path(__file__).resolve().parents[2]
BUNDLED = sorted((ROOT / "missions").rglob("*.mission"))


def one(line: str, **kw) -> str:
    return format_text(line + "\n", **kw).removesuffix("\n")


@pytest.mark.parametrize(
    ("written", "canonical"),
    [
        ("base   hb  at (0,0)", "base hb at (0, 0)"),
        ("base hb at ( 0 , -3 )", "base hb at (0, -3)"),
        ("\t  radio\trange   7  ", "radio range 7"),
        ("link (3,0)--(6,0)", "link (3, 0) -- (6, 0)"),
        ("nofly a--b", "nofly a -- b"),
        ("optimize length ,staleness", "optimize length, staleness"),
        ("at step 3 :fail r1,r2 , r3", "at step 3: fail r1, r2, r3"),
        ("at step 3:divert u1 to(4,4)", "at step 3: divert u1 to (4, 4)"),
        ('include   "common/ranges.mission"', 'include "common/ranges.mission"'),
        ('mission m   "a  description"', 'mission m "a  description"'),
        ("waypoints from(0,0)to(12,12)step 3", "waypoints from (0, 0) to (12, 12) step 3"),
    ],
)
def test_generic_spacing_rules(written: str, canonical: str) -> None:
    assert one(written) == canonical


# Statements other branches are adding to the grammar right now: as plain token
# lines they are laid out by the same rules, with no code that knows them.
NEW_STATEMENTS = [
    ("network   bandwidth  2", "network bandwidth 2"),
    ("picture size 3   ", "picture size 3"),
    ("network  priority mission", "network priority mission"),
    ("cell 25  m", "cell 25 m"),
    ("altitude   60 m", "altitude 60 m"),
    ("step duration 10  s", "step duration 10 s"),
    ("lost  link   hold", "lost link hold"),
    ("share \t plans  ", "share plans"),
    # The grammar's decimal is an INT and a FRACTION token: written as one number.
    ("origin 47.397742 ,  8.545594", "origin 47.397742, 8.545594"),
    ("altitude 60.5 m", "altitude 60.5 m"),
]


@pytest.mark.parametrize(("written", "canonical"), NEW_STATEMENTS)
def test_statements_the_formatter_has_never_seen_follow_the_same_rules(
    written: str, canonical: str
) -> None:
    assert one(written) == canonical


UPCOMING = ("%", "->", "47.39", ".39")
"""Text that statements being added to the grammar lex, and that the grammar may not lex yet."""


def _lexes(terminal: TerminalDef) -> bool:
    return any(re.fullmatch(terminal.pattern.to_regexp(), text) for text in UPCOMING)


# The lexer as it was before those statements (their terminals taken out, if merged), and
# one that knows them: the names are the test's own, so they never clash with the grammar's.
OLDER_LEXER = LayoutScanner([t for t in mission_parser().terminals if not _lexes(t)])
NEWER_LEXER = LayoutScanner(
    [
        *mission_parser().terminals,
        TerminalDef("TEST_PERCENT", PatternStr("%")),
        TerminalDef("TEST_ARROW", PatternStr("->")),
        TerminalDef("TEST_DECIMAL", PatternRE(r"-?[0-9]+\.[0-9]+"), priority=1),
    ]
)


@pytest.mark.parametrize(
    ("written", "canonical"),
    [
        ("network loss 5 % to 40 %", "network loss 5% to 40%"),
        ("traffic r4->hb rate 2 from step 3", "traffic r4 -> hb rate 2 from step 3"),
        ("origin 47.39 ,8.54", "origin 47.39, 8.54"),
    ],
)
def test_tokens_a_newer_lexer_knows_get_the_generic_rules(written: str, canonical: str) -> None:
    assert one(written, scanner=NEWER_LEXER) == canonical


@pytest.mark.parametrize(
    "line",
    [
        "network loss 5%   to 40%  ",
        "traffic r4 ->hb rate 2",
        "origin 47.39,   8.54",
    ],
)
def test_a_line_with_tokens_the_lexer_does_not_know_is_left_byte_identical(line: str) -> None:
    text = f"mission  m\n{line}\nrelay   r1 at (1,1)\n"
    assert format_text(text, scanner=OLDER_LEXER) == f"mission m\n{line}\nrelay r1 at (1, 1)\n"


@pytest.mark.parametrize(
    "line",
    [
        'target t at (1, 2) "unterminated',
        "base hb at (0,\r0)",
        "relay r1 @ (3, 0)   ",
        "horizon 5 ; horizon 6",
    ],
)
def test_a_line_the_lexer_cannot_read_is_left_byte_identical(line: str) -> None:
    text = f"mission  m\n{line}\nrelay   r1 at (1,1)\n"
    assert format_text(text) == f"mission m\n{line}\nrelay r1 at (1, 1)\n"


def test_comments_stay_where_they_were_with_their_text_untouched() -> None:
    text = "#  header   comment  \nmission m # the name\n   # indented note\nhorizon 9\n"
    assert format_text(text) == (
        "#  header   comment\nmission m  # the name\n# indented note\nhorizon 9\n"
    )


def test_the_description_line_is_indented_under_the_mission_line() -> None:
    assert format_text('mission m\n"what it is"\nhorizon 9\n') == (
        'mission m\n  "what it is"\nhorizon 9\n'
    )
    assert format_text('mission m\n\n# note\n    "what it is"\n') == (
        'mission m\n\n# note\n  "what it is"\n'
    )


def test_continuation_lines_are_indented_by_four() -> None:
    text = "optimize length,\nstaleness\nbase hb at (0,\n         0)\nat step 2: fail r1,\n  r2\n"
    assert format_text(text) == (
        "optimize length,\n    staleness\nbase hb at (0,\n    0)\nat step 2: fail r1,\n    r2\n"
    )


def test_blank_lines_are_capped_at_one_and_trimmed_at_both_ends() -> None:
    text = "\n\n  \nmission m\n\n\n\t\nhorizon 9\n\n\n"
    assert format_text(text) == "mission m\n\nhorizon 9\n"


def test_the_file_ends_with_exactly_one_line_break() -> None:
    assert format_text("mission m") == "mission m\n"
    assert format_text("") == ""
    assert format_text("\n \n") == ""


def test_windows_line_breaks_are_kept() -> None:
    assert format_text("mission m\r\nhorizon  9\r\n") == "mission m\r\nhorizon 9\r\n"


def test_a_run_of_same_kind_declarations_is_aligned() -> None:
    text = (
        "relay r1 at (3, 0)\nrelay r10 at (6, 0)  # far\nrelay relay_x at r1\n"
        "target t1 at (9, 9)\n\nuav u1 at hb\nuav u22 at hb\n"
    )
    assert format_text(text) == (
        "relay r1      at (3, 0)\nrelay r10     at (6, 0)  # far\nrelay relay_x at r1\n"
        "target t1 at (9, 9)\n\nuav u1  at hb\nuav u22 at hb\n"
    )


def test_a_blank_line_or_comment_ends_an_alignment_run() -> None:
    text = "relay r1 at (3, 0)\n# east\nrelay r10 at (6, 0)\n"
    assert format_text(text) == text


def test_alignment_is_dropped_when_the_names_change() -> None:
    aligned = "uav u1  at hb\nuav u22 at hb\n"
    assert format_text(aligned) == aligned
    assert format_text(aligned.replace("u22", "u2")) == "uav u1 at hb\nuav u2 at hb\n"


@pytest.mark.parametrize("path", BUNDLED, ids=lambda p: p.name)
def test_formatting_is_idempotent_on_the_bundled_missions(path: Path) -> None:
    once = format_text(path.read_text(encoding="utf-8"))
    assert format_text(once) == once


def test_format_source_refuses_a_file_with_a_syntax_error() -> None:
    with pytest.raises(MissionError) as caught:
        format_source("mission m\nbase hb at (0,0\n", "bad.mission")
    assert caught.value.diagnostics[0].code == "E014"


def test_format_source_refuses_a_layout_that_would_change_the_statements(monkeypatch) -> None:
    monkeypatch.setattr(formatter_module, "format_text", lambda text: text.replace("9", "8"))
    with pytest.raises(FormatError):
        format_source("mission m\nhorizon 9\n")


def test_format_source_refuses_a_layout_that_no_longer_parses(monkeypatch) -> None:
    monkeypatch.setattr(formatter_module, "format_text", lambda text: text + "(\n")
    with pytest.raises(FormatError, match="no longer parses"):
        format_source("mission m\nhorizon 9\n")
