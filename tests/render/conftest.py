"""Missions, plans and traces shared by the render tests (built in Python, no parser needed)."""

from __future__ import annotations

import pytest

from tests.render.tracebuilder import build_trace, trace_text
from tests.support.missions import tiny_mission
from uavdsl.model import Mission
from uavdsl.plan import Metrics, Plan, TargetMetrics
from uavdsl.render.trace import Trace, parse_trace

PAPER_RELAYS = {
    "r1": (0, 6),
    "r2": (6, 0),
    "r3": (6, 6),
    "r4": (3, 12),
    "r5": (9, 12),
    "r6": (12, 9),
    "r7": (6, 15),
}
PAPER_TARGETS = {"t1": (12, 21), "t2": (18, 21), "t3": (21, 15)}

U1 = ((0, 0), (3, 3), (6, 6), (9, 9), (12, 12), (12, 15), (12, 18), (12, 21), (15, 21), (18, 21))
U2 = ((0, 0), (3, 3), (6, 6), (9, 9), (9, 12), (9, 15), (9, 15), (9, 12), (9, 9))


def paper_mission() -> Mission:
    """The paper's layout on the 3-unit lattice, with a link and a nofly pair."""
    return tiny_mission(
        name="relay_failure",
        targets=PAPER_TARGETS,
        relays=PAPER_RELAYS,
        uavs={"u1": "hb", "u2": "hb"},
        locations=[(x, y) for x in range(0, 22, 3) for y in range(0, 22, 3)],
        radio_range=7,
        move_range=3,
        horizon=40,
        links=[((0, 0), (6, 6))],
        nofly=[((3, 3), (3, 6))],
    )


def paper_mission_text() -> str:
    """:func:`paper_mission` as a mission file (the tests must not depend on the bundled one)."""
    lines = ["mission relay_failure", "radio range 7", "move range 3", "horizon 40"]
    lines.append("base hb at (0, 0)")
    lines += [f"relay {r} at ({x}, {y})" for r, (x, y) in PAPER_RELAYS.items()]
    lines += [f"target {t} at ({x}, {y})" for t, (x, y) in PAPER_TARGETS.items()]
    lines += ["waypoints from (0, 0) to (21, 21) step 3", "uav u1 at hb", "uav u2 at hb"]
    lines += ["link (0, 0) -- (6, 6)", "nofly (3, 3) -- (3, 6)"]
    return "\n".join(lines) + "\n"


def small_mission() -> Mission:
    """Three locations in a row, one relay, one target, one UAV: the golden picture's mission."""
    return tiny_mission(
        name="small",
        targets={"t1": (6, 0)},
        relays={"r1": (3, 0)},
        uavs={"u1": "hb"},
        radio_range=3,
        move_range=3,
        horizon=4,
    )


def paper_plan() -> Plan:
    targets = {t: TargetMetrics(None, None) for t in PAPER_TARGETS}
    return Plan("relay_failure", "aware", True, {"u1": U1, "u2": U2}, Metrics(targets, None))


AGENTS = {
    6: {
        "u2": {
            "unexpected": ["obs(in_contact(u2,hb),false,6)"],
            "explanation": ["break(r5)", "break(r6)", "break(r7)"],
            "replanned": True,
            "plan": [[9, 15], [9, 12], [9, 9], [6, 6]],
            "note": "base not in contact; replanning",
        }
    },
    8: {"u1": {"unexpected": ["obs(at(u2,(12,21)),false,8)"], "note": "u2 is not here"}},
}


def paper_trace_lines(summary: bool = True) -> list[dict]:
    return build_trace(
        paper_mission(),
        {"u1": U1, "u2": U2},
        steps=10,
        failures={6: ["r5", "r6", "r7"]},
        statuses={9: {"u2": "aborted"}},
        agents=AGENTS,
        summary=summary,
    )


def paper_trace_text() -> str:
    return trace_text(paper_trace_lines())


def paper_trace() -> Trace:
    return parse_trace(paper_trace_text(), "run.jsonl")


@pytest.fixture
def paper() -> Mission:
    return paper_mission()


@pytest.fixture
def trace() -> Trace:
    return paper_trace()
