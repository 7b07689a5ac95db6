"""The geo-reference statements (docs/export.md) reach the Mission, and nothing else changes."""

from __future__ import annotations

from pathlib import Path

import pytest

from uavdsl.checks.resolve import check
from uavdsl.compile import compile_mission
from uavdsl.grammar.loader import load_text
from uavdsl.model import GeoReference

ROOT = Path(__file__).resolve().parents[2]
BASIC = (
    "mission m\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
)


def checked(text: str):
    return check(load_text(text, "m.mission"))


def test_a_mission_without_origin_has_no_geo_reference() -> None:
    assert checked(BASIC).mission.geo is None


def test_origin_and_cell_give_a_geo_reference_with_the_documented_defaults() -> None:
    mission = checked(BASIC + "origin 47.397742, -8.545594\ncell 12.5 m\n").mission
    assert mission.geo == GeoReference(47.397742, -8.545594, 12.5, 50.0, 10.0)


def test_every_geo_statement_is_kept_with_its_decimals() -> None:
    text = BASIC + "origin -33.9, 151.2\ncell 25 m\naltitude 60.5 m\nstep duration 2.5 s\n"
    geo = checked(text).mission.geo
    assert (geo.latitude, geo.longitude, geo.cell, geo.altitude, geo.step_duration) == (
        -33.9,
        151.2,
        25.0,
        60.5,
        2.5,
    )
    assert geo.span.line == 7


def test_cell_without_unit_says_how_to_write_it() -> None:
    result = checked(BASIC + "origin 47.4, 8.5\ncell 25\n")
    (error,) = result.errors
    assert (error.code, error.span.line, error.span.column) == ("E804", 8, 6)
    assert error.help == "write `cell 25 m`"


def test_the_names_m_and_s_stay_names() -> None:
    # `mission m` and a waypoint `s`: units are words, not keywords.
    assert checked(BASIC + "waypoint s at (0, 3)\norigin 1, 2\ncell 5 m\n").errors == ()


@pytest.mark.parametrize("strategy", ["aware", "optimistic", "unaware"])
def test_geo_statements_do_not_change_the_asp_program(strategy: str) -> None:
    source = (ROOT / "missions" / "relay_failure.mission").read_text(encoding="utf-8")
    plain = checked(source).mission
    geo = checked(
        source + "origin 47.397742, 8.545594\ncell 25 m\naltitude 60 m\nstep duration 10 s\n"
    ).mission
    assert geo.geo is not None and plain.geo is None
    assert compile_mission(geo, strategy).facts == compile_mission(plain, strategy).facts
