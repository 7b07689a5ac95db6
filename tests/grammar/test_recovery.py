"""The parser recovers at the next statement: every syntax error of a file in one run, capped.

And the messages a new user meets first: a case slip in a keyword, a decimal
point in a coordinate, a unit after a range.
"""

from __future__ import annotations

import pytest

from uavdsl.diagnostics import Diagnostic, MissionError
from uavdsl.grammar.parser import MAX_SYNTAX_ERRORS, parse

HEAD = "mission m\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\n"


def errors_of(text: str) -> tuple[Diagnostic, ...]:
    with pytest.raises(MissionError) as caught:
        parse(text, "f.mission")
    return caught.value.diagnostics


def test_every_broken_statement_is_reported_in_one_run():
    text = HEAD + "relay r1 at (0 6)\nreley r2 at (6, 0)\nuav u1 at hb\nlink hb (3, 0)\n"
    found = [(d.code, d.span.line) for d in errors_of(text)]
    assert found == [("E012", 6), ("E011", 7), ("E010", 9)]


def test_a_statement_continued_over_lines_is_set_aside_whole():
    text = HEAD + "at step 2: fail hb,\n  r1 r2\nuav u1 at (0 0)\n"
    found = [(d.code, d.span.line) for d in errors_of(text)]
    assert found == [("E012", 7), ("E012", 8)]


def test_an_unclosed_parenthesis_does_not_hide_the_errors_after_it():
    text = HEAD + "relay r1 at (0, 6\nrelay r2 at (6, 0)\nuav u1 at hb\nUAV u2 at hb\n"
    found = [d.code for d in errors_of(text)]
    assert found[0] == "E014" and found[-1] == "E011"


def test_the_number_of_errors_reported_is_capped():
    text = HEAD + "reley r1 at (0, 6)\n" * (MAX_SYNTAX_ERRORS + 10)
    assert len(errors_of(text)) == MAX_SYNTAX_ERRORS


def test_a_case_slip_in_a_keyword_suggests_the_keyword():
    (d,) = errors_of(HEAD + "UAV u1 at hb\n")
    assert (d.code, d.message) == ("E011", "unknown statement `UAV`; did you mean `uav`?")
    assert d.help == "`uav NAME at PLACE`"


def test_a_decimal_coordinate_says_coordinates_are_integer_grid_units():
    # The grammar reads decimals (for the geo statements), so `6.5` is one
    # number where a whole one belongs: E010, with the help naming who may use it.
    (d,) = errors_of(HEAD + "relay r1 at (6.5, 0)\n")
    assert d.code == "E010"
    assert d.message == "expected a whole number, found the decimal `6.5`"
    assert "grid coordinates, ranges and steps are integers" in (d.help or "")
    assert (d.span.line, d.span.column) == (6, 15)


def test_a_unit_after_a_range_says_ranges_have_no_unit():
    (d,) = errors_of("mission m\nradio range 800 m\n")
    assert d.code == "E010"
    assert d.message == "`m` after the number: ranges are in grid units, written without a unit"
    assert d.help.startswith("write `radio range 800`")
