"""Syntax errors in and around the geo-reference statements: located, in words, with help."""

from __future__ import annotations

import pytest

from uavdsl.diagnostics import MissionError
from uavdsl.grammar.parser import parse


def first_error(text: str):
    with pytest.raises(MissionError) as caught:
        parse("mission m\n" + text + "\n", "g.mission")
    return caught.value.diagnostics[0]


@pytest.mark.parametrize(
    ("text", "code", "column", "message", "help"),
    [
        (
            "origin 47.39 8.54",
            "E012",
            14,
            "expected `,` between the latitude and the longitude, found number `8`",
            "`origin LAT, LON`",
        ),
        ("origin 47.39", "E010", 13, "expected `,`", "`origin LAT, LON`"),
        ("origin 47 .39, 8", "E010", 11, "without spaces", "in one piece"),
        ("origin 47., 8", "E018", 10, "unexpected character `.`", "both sides of the point"),
        ("horizon 4.5", "E010", 10, "expected a whole number, found the decimal `4.5`", "integers"),
        ("base hb at (1.5, 2)", "E010", 14, "the decimal `1.5`", "take decimals"),
        ("cell m", "E010", 6, "expected a number", "`cell N m`"),
        ("step 10 s", "E010", 6, "expected `duration`", "`step duration N s`"),
        ("altitud 60 m", "E011", 1, "did you mean `altitude`?", "`altitude N m`"),
        ("origin 1." + "0" * 13 + ", 2", "E005", 9, "13 digits after the point", "7 decimals"),
    ],
)
def test_geo_syntax_errors(text: str, code: str, column: int, message: str, help: str) -> None:
    d = first_error(text)
    assert (d.code, d.span.line, d.span.column) == (code, 2, column), d
    assert message in d.message
    assert help in (d.help or "")


@pytest.mark.parametrize("word", ["origin", "cell", "altitude", "duration"])
def test_the_new_keywords_are_not_names(word: str) -> None:
    assert first_error(f"relay {word} at (0, 0)").code == "E015"
