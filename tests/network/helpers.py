"""Small missions written inline, for the network's tests."""

from __future__ import annotations

from uavdsl.checks.resolve import check_statements
from uavdsl.grammar.parser import parse
from uavdsl.model import Mission


def mission(text: str) -> Mission:
    """A checked mission from its text (the test fails on any error)."""
    result = check_statements("t.mission", parse(text, "t.mission").statements)
    assert result.mission is not None, [f"{d.code} {d.message}" for d in result.errors]
    return result.mission


CHAIN = """mission chain
radio range 5
move range 5
base hb at (0, 0)
relay r1 at (5, 0)
relay r2 at (10, 0)
target t1 at (15, 0)
uav u1 at t1
"""
"""A relay chain: u1 at t1 -- r2 -- r1 -- hb, links of length 5 (the radio range)."""
