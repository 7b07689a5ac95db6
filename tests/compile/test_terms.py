"""Names and locations map to ASP terms safely and reversibly (uavdsl.compile.terms)."""

from __future__ import annotations

import clingo
import pytest
from hypothesis import given
from hypothesis import strategies as st

from uavdsl.compile.terms import (
    TermError,
    name_term,
    point_term,
    symbol_int,
    symbol_name,
    symbol_point,
)

AWKWARD = ["u1", "U1", "_x", "_", "not", "Not", "a", "x_Y9", "inf", "sup", "base", "uav", "Z"]

mission_names = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,12}", fullmatch=True)


def _parse_back(text: str) -> list[clingo.Symbol]:
    """Ground the facts with clingo and return the arguments of every p/1 atom."""
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], text)
    ctl.ground([("base", [])])
    return [a.symbol.arguments[0] for a in ctl.symbolic_atoms.by_signature("p", 1)]


@pytest.mark.parametrize("name", AWKWARD)
def test_awkward_name_round_trips_through_clingo(name: str) -> None:
    (sym,) = _parse_back(f"p({name_term(name)}).")
    assert symbol_name(sym) == name


def test_lowercase_name_is_a_readable_constant() -> None:
    assert str(name_term("u1")) == "u1"


@pytest.mark.parametrize("name", ["U1", "_x", "not"])
def test_name_that_is_not_a_constant_becomes_a_string(name: str) -> None:
    assert str(name_term(name)) == f'"{name}"'


@given(st.lists(mission_names, min_size=1, max_size=8, unique=True))
def test_distinct_names_stay_distinct_and_round_trip(names: list[str]) -> None:
    text = "\n".join(f"p({name_term(n)})." for n in names)
    back = sorted(symbol_name(s) for s in _parse_back(text))
    assert back == sorted(names)


@given(st.integers(-1_000_000, 1_000_000), st.integers(-1_000_000, 1_000_000))
def test_location_round_trips_through_clingo(x: int, y: int) -> None:
    (sym,) = _parse_back(f"p({point_term((x, y))}).")
    assert symbol_point(sym) == (x, y)


def test_name_text_cannot_inject_rules() -> None:
    # Even a string that is not a legal mission name stays one term.
    (sym,) = _parse_back(f"p({name_term('x). q(1')}).")
    assert symbol_name(sym) == "x). q(1"


@pytest.mark.parametrize(
    "sym",
    [clingo.Number(3), clingo.Function("f", [clingo.Number(1)]), clingo.Tuple_([])],
)
def test_symbol_that_is_no_name_is_rejected(sym: clingo.Symbol) -> None:
    with pytest.raises(TermError):
        symbol_name(sym)


def test_symbol_that_is_no_location_is_rejected() -> None:
    with pytest.raises(TermError):
        symbol_point(clingo.Tuple_([clingo.Number(1), clingo.String("a")]))
    with pytest.raises(TermError):
        symbol_int(clingo.String("1"))
