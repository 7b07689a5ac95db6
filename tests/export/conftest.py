"""A small geo-referenced mission with a hand-written plan: a wait and a rendezvous."""

from __future__ import annotations

import pytest

from uavdsl.checks.resolve import check
from uavdsl.grammar.loader import load_text
from uavdsl.model import Mission
from uavdsl.plan import Metrics, Plan

RENDEZVOUS = """\
mission rendezvous
radio range 3
move range 3
origin 47.397742, 8.545594
cell 20 m
altitude 40 m
step duration 10 s
base hb at (0, 0)
relay r1 at (0, 3)
target t1 at (6, 0)
target t2 at (0, 6)
waypoints from (0, 0) to (6, 6) step 3
uav u1 at hb
uav u2 at hb
"""

# u1 flies east to t1 and north to (6, 3), u2 waits two steps at (0, 3): both
# meet at (3, 3) at step 4. They share the base at step 0.
PATHS = {
    "u1": ((0, 0), (3, 0), (6, 0), (6, 3), (3, 3)),
    "u2": ((0, 0), (0, 3), (0, 3), (0, 3), (3, 3)),
}


def mission_from(text: str, path: str = "m.mission") -> Mission:
    result = check(load_text(text, path))
    assert result.mission is not None, result.errors
    return result.mission


def plan_of(mission: Mission, paths: dict) -> Plan:
    return Plan(mission.name, "aware", True, paths, Metrics({}, len(next(iter(paths.values())))))


@pytest.fixture
def rendezvous() -> Mission:
    return mission_from(RENDEZVOUS, "rendezvous.mission")


@pytest.fixture
def rendezvous_plan(rendezvous: Mission) -> Plan:
    return plan_of(rendezvous, PATHS)
