"""Each typical syntax mistake gets its own code, a precise position and words a user knows.

The message never shows Lark's names (``$END``, ``__ANON_0``, ``NAME``); each
test names the mistake it covers.
"""

from __future__ import annotations

import re

import pytest

from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.grammar.errors import EXAMPLES
from uavdsl.grammar.parser import parse

HEAD = "mission m\n"


def error_of(text: str) -> Diagnostic:
    with pytest.raises(MissionError) as caught:
        parse(text, "f.mission")
    (diagnostic,) = caught.value.diagnostics
    return diagnostic


def where(d: Diagnostic) -> str:
    return f"{d.span.line}:{d.span.column}-{d.span.end_line}:{d.span.end_column}"


def test_missing_comma_in_a_coordinate() -> None:
    d = error_of(HEAD + "base hb at (0 0)")
    assert (d.code, where(d)) == ("E012", "2:15-2:16")
    assert d.message == "expected `,` between the two numbers of a coordinate, found number `0`"
    assert d.help == "a coordinate is written `(X, Y)`"


@pytest.mark.parametrize(
    "statement",
    [
        "uav u at (0 0)",
        "link (0 0) -- a",
        "nofly a -- (0 0)",
        "waypoints from (0 0) to (3, 3) step 3",
        "waypoints from (0, 0) to (3 3) step 3",
        "at step 1: divert u to (0 0)",
        "at step 1: block (0 0) -- a",
    ],
)
def test_missing_comma_in_a_coordinate_in_every_statement(statement: str) -> None:
    assert error_of(HEAD + statement).code == "E012"


def test_missing_comma_in_an_event_list() -> None:
    d = error_of(HEAD + "at step 3: fail r1 r2")
    assert (d.code, where(d)) == ("E012", "2:20-2:22")
    assert d.message == "expected `,` between the names, found name `r2`"


def test_missing_comma_between_objectives() -> None:
    d = error_of(HEAD + "optimize length staleness")
    assert (d.code, where(d)) == ("E012", "2:17-2:26")


def test_missing_at_before_a_coordinate() -> None:
    d = error_of(HEAD + "relay r1 (0, 6)")
    assert (d.code, where(d)) == ("E013", "2:10-2:11")
    assert d.message == "expected `at` before the place, found `(`"
    assert d.help == "the statement is written `relay NAME at PLACE`"


def test_missing_at_before_a_name() -> None:
    d = error_of(HEAD + "uav u1 hb")
    assert (d.code, d.message) == ("E013", "expected `at` before the place, found name `hb`")
    assert d.help == "the statement is written `uav NAME at PLACE`"


def test_unknown_statement_suggests_the_closest_keyword() -> None:
    d = error_of(HEAD + "reley r1 at (0, 6)")
    assert (d.code, where(d)) == ("E011", "2:1-2:6")
    assert d.message == "unknown statement `reley`; did you mean `relay`?"
    assert d.help == "`relay NAME at PLACE`"


def test_unknown_statement_without_a_close_keyword_lists_the_statements() -> None:
    d = error_of(HEAD + "frobnicate r1")
    assert d.message == "unknown statement `frobnicate`"
    assert d.help is not None and "`waypoints`" in d.help and "`at`" in d.help


def test_a_keyword_glued_to_a_name_is_one_word() -> None:
    d = error_of(HEAD + "linkw1 -- w2")
    assert (d.code, d.message) == ("E011", "unknown statement `linkw1`; did you mean `link`?")


def test_an_event_word_cannot_start_a_statement() -> None:
    d = error_of(HEAD + "fail r1")
    assert (d.code, d.message) == ("E011", "`fail` cannot start a statement")
    assert d.help is not None and "at step N" in d.help


def test_unclosed_parenthesis_points_back_at_the_opening_one() -> None:
    d = error_of(HEAD + "base hb at (0, 0\nrelay r1 at (1, 1)\n")
    assert (d.code, where(d)) == ("E014", "3:1-3:6")
    assert d.notes == (("the parenthesis opened here", Span("f.mission", 2, 12, 2, 13)),)
    assert d.help is not None and "`)`" in d.help


def test_unclosed_parenthesis_at_the_end_of_the_file() -> None:
    d = error_of(HEAD + "base hb at (0,\n")
    assert (d.code, where(d)) == ("E014", "2:15-2:15")
    assert d.notes[0][1] == Span("f.mission", 2, 12, 2, 13)


def test_a_keyword_used_as_a_declared_name() -> None:
    d = error_of(HEAD + "base relay at (0, 0)")
    assert (d.code, where(d)) == ("E015", "2:6-2:11")
    assert d.message == "`relay` is a keyword and cannot be used as a name"
    assert d.help == "choose another name, such as `relay_1`"


def test_a_keyword_used_as_a_place() -> None:
    d = error_of(HEAD + "uav u1 at base")
    assert (d.code, where(d)) == ("E015", "2:11-2:15")


def test_a_keyword_where_a_separator_is_expected_is_not_called_a_name() -> None:
    d = error_of(HEAD + "at step 3: fail r1 abort")
    assert d.code == "E012"
    assert d.message == "expected `,` between the names, found keyword `abort`"


def test_missing_step_keyword_in_an_event() -> None:
    d = error_of(HEAD + "at 3: fail r1")
    assert (d.code, where(d)) == ("E016", "2:4-2:5")
    assert d.message == "expected `step` after `at`, found number `3`"


def test_missing_step_number_in_an_event() -> None:
    d = error_of(HEAD + "at step: fail r1")
    assert (d.code, where(d)) == ("E016", "2:8-2:9")
    assert d.message == "expected the step number after `step`, found `:`"


def test_missing_colon_in_an_event() -> None:
    d = error_of(HEAD + "at step 3 fail r1")
    assert (d.code, where(d)) == ("E016", "2:11-2:15")
    assert d.message == "expected `:` after the step number, found keyword `fail`"


def test_unknown_event_suggests_the_closest_one() -> None:
    d = error_of(HEAD + "at step 3: repiar r1")
    assert (d.code, where(d)) == ("E016", "2:12-2:18")
    assert d.message == "unknown event `repiar`; did you mean `repair`?"


def test_missing_event_after_the_colon() -> None:
    d = error_of(HEAD + "at step 3:\n")
    assert (d.code, d.message) == ("E016", "expected an event after `:`, found the end of the line")


def test_divert_without_to() -> None:
    d = error_of(HEAD + "at step 3: divert u1 (0, 0)")
    assert (d.code, where(d)) == ("E016", "2:22-2:23")
    assert d.help == "write `at step N: divert UAV to PLACE`"


def test_stray_character() -> None:
    d = error_of(HEAD + "base hb at (0, 0) @")
    assert (d.code, where(d), d.message) == ("E018", "2:19-2:20", "unexpected character `@`")


@pytest.mark.parametrize(
    ("text", "help_fragment"),
    [
        ("radio range = 7", "no `=`"),
        ("base b at (0;0)", "without `;`"),
        ("base b at (0, - 3)", "`-3`"),
        ("base b\u00e9 at (0, 0)", "ASCII"),
        ("include 'x.mission'", "double quotes"),
    ],
)
def test_stray_character_help(text: str, help_fragment: str) -> None:
    d = error_of(HEAD + text)
    assert d.code == "E018"
    assert d.help is not None and help_fragment in d.help


def test_an_invisible_stray_character_is_named_by_its_code_point() -> None:
    d = error_of(HEAD + "radio range 7\x07")
    assert d.message == "unexpected character U+0007"


def test_unterminated_string_underlines_the_rest_of_the_line() -> None:
    d = error_of(HEAD + 'include "common.mission\nradio range 7')
    assert (d.code, where(d)) == ("E019", "2:9-2:24")


def test_description_after_another_statement() -> None:
    d = error_of(HEAD + 'radio range 7\n"a description"')
    assert (d.code, where(d)) == ("E017", "3:1-3:16")
    assert d.message == "a description string must directly follow the `mission` line"


def test_second_description() -> None:
    d = error_of('mission m "one"\n"two"')
    assert (d.code, d.message) == ("E017", "the mission already has a description")


def test_trailing_comma_points_at_the_comma() -> None:
    d = error_of(HEAD + "at step 3: fail r1,\nat step 4: abort u1")
    assert (d.code, where(d)) == ("E010", "2:19-2:20")
    assert "continues the statement" in d.message


def test_general_error_says_what_was_expected_in_words() -> None:
    d = error_of(HEAD + "uav u1 at hb extra")
    assert (d.code, where(d)) == ("E010", "2:14-2:19")
    assert d.message == "expected the end of the line, found name `extra`"
    assert d.help == "the statement is written `uav NAME at PLACE`"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("base hb at", "expected a name or a coordinate `(X, Y)`, found the end of the file"),
        ("base hb at\n", "expected a name or a coordinate `(X, Y)`, found the end of the line"),
        ("radio range x", "expected a number, found name `x`"),
        ("link a b", "expected `--`, found name `b`"),
        ("link (0, 0) (1, 1)", "expected `--`, found `(`"),
        ("include common", 'expected a quoted string "...", found name `common`'),
        ("waypoints from (0, 0) to (3, 3) 3", "expected `step`, found number `3`"),
        ("radio 7", "expected `range`, found number `7`"),
        ("7", "expected a statement, found number `7`"),
    ],
)
def test_expected_tokens_in_words(text: str, message: str) -> None:
    d = error_of(HEAD + text)
    assert d.code == "E010"
    assert d.message == message


def test_missing_mission_name() -> None:
    d = error_of("mission\nradio range 7")
    assert (d.code, where(d), d.message) == (
        "E010",
        "1:8-1:8",
        "expected a name, found the end of the line",
    )


_LARK_WORDS = re.compile(r"\$END|__ANON|\b(NAME|INT|STRING|LPAR|RPAR|COMMA|_NL|DASHES)\b")
_LARK_INTERNALS = re.compile(r"\$END|__ANON|\b(LPAR|RPAR|COMMA|_NL|DASHES)\b")
"""Help lines may show statement shapes (`uav NAME at PLACE`), never Lark internals."""


@pytest.mark.parametrize(
    "text",
    [text for texts in EXAMPLES.values() for text in texts]
    + ["base hb at (0, 0))", "(", ")", "--", ":", ",", "mission m m", "uav u1 at hb --"],
)
def test_no_message_shows_lark_terminal_names(text: str) -> None:
    d = error_of(HEAD + text)
    assert not _LARK_WORDS.search(d.message), d.message
    assert not _LARK_INTERNALS.search(d.help or ""), d.help


def test_every_example_of_a_mistake_is_matched_to_its_own_label() -> None:
    from uavdsl.grammar import errors

    for label, texts in EXAMPLES.items():
        for text in texts:
            for variant in (text, HEAD + text):
                error = errors._example_error(variant)
                assert errors._match_example(error, errors._expected_terminals(error)) == label
