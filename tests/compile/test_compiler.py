"""The compiler: deterministic, readable instance facts and the right modules per strategy."""

from __future__ import annotations

import os
from pathlib import Path

import clingo
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.support.missions import line_mission, tiny_mission
from uavdsl.compile import STRATEGIES, compile_mission, compiler, module_path
from uavdsl.compile.compiler import twins, uav_link_encoding, uav_link_facts
from uavdsl.compile.terms import symbol_name, symbol_point
from uavdsl.model import squared_distance

GOLDEN = Path(__file__).parent / "golden"


def _golden_missions():
    return {
        "line_relay": line_mission(4, targets={"t1": 4}, relays={"r1": 1}, uavs=("u1", "u2")),
        "awkward": tiny_mission(
            base_name="Base",
            targets={"not": (2, 0)},
            relays={"_r": (0, 2), "R2": (9, 9)},
            uavs={"U1": "Base"},
            locations=[(1, 0), (0, 1)],
            radio_range=2,
            move_range=1,
            horizon=6,
            objectives=("staleness", "length"),
        ),
    }


def _facts(text: str) -> list[clingo.Symbol]:
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], text)
    ctl.ground([("base", [])])
    return [a.symbol for a in ctl.symbolic_atoms if a.is_fact]


@pytest.mark.parametrize("strategy", STRATEGIES)
@pytest.mark.parametrize("name", ["line_relay", "awkward"])
def test_instance_facts_match_golden_file(name: str, strategy: str) -> None:
    facts = compile_mission(_golden_missions()[name], strategy).facts
    path = GOLDEN / f"{name}_{strategy}.lp"
    if os.environ.get("UAVDSL_UPDATE_GOLDEN") == "1":
        path.write_text(facts, encoding="utf-8")
    assert path.exists(), f"missing {path}; regenerate with UAVDSL_UPDATE_GOLDEN=1"
    assert facts == path.read_text(encoding="utf-8")


def test_compiling_twice_gives_identical_text() -> None:
    mission = _golden_missions()["line_relay"]
    assert compile_mission(mission).facts == compile_mission(mission).facts


@pytest.mark.parametrize(
    ("strategy", "modules"),
    [
        ("aware", ("motion.lp", "network.lp", "pictures.lp", "aware.lp", "planning.lp")),
        ("optimistic", ("motion.lp", "pictures.lp", "optimistic.lp", "planning.lp")),
        ("unaware", ("motion.lp", "pictures.lp", "unaware.lp", "planning.lp")),
    ],
)
def test_each_strategy_loads_its_own_network_module(strategy: str, modules: tuple) -> None:
    program = compile_mission(_golden_missions()["line_relay"], strategy)
    assert program.module_names == modules
    assert all(p.is_file() for p in program.modules)


def test_awkward_names_are_facts_that_map_back() -> None:
    mission = _golden_missions()["awkward"]
    facts = _facts(compile_mission(mission, "aware").facts)
    uavs = {symbol_name(s.arguments[0]) for s in facts if s.match("uav", 1)}
    targets = {symbol_name(s.arguments[0]) for s in facts if s.match("target", 1)}
    relays = {symbol_name(s.arguments[0]) for s in facts if s.match("relay", 1)}
    assert (uavs, targets, relays) == ({"U1"}, {"not"}, {"_r", "R2"})
    starts = {symbol_point(s.arguments[1]) for s in facts if s.match("start", 2)}
    assert starts == {(0, 0)}


def test_fixed_network_components_are_named_by_first_member() -> None:
    mission = _golden_missions()["awkward"]
    facts = _facts(compile_mission(mission, "aware").facts)
    members = {
        symbol_name(s.arguments[0]): symbol_name(s.arguments[1])
        for s in facts
        if s.match("member", 2)
    }
    # Base and _r are 2 apart (radio range 2): one component; R2 is far away.
    assert members == {"Base": "Base", "_r": "Base", "R2": "R2"}
    covers = {
        (symbol_name(s.arguments[0]), symbol_point(s.arguments[1]))
        for s in facts
        if s.match("covers", 2)
    }
    assert covers == {("Base", p) for p in mission.locations if p != (9, 9)} | {("R2", (9, 9))}


_LINK_FACTS = ("in_range(", "x_near(", "y_near(", "radio_reach(")


def test_radio_facts_only_for_the_aware_strategy() -> None:
    mission = _golden_missions()["line_relay"]
    assert "x_near(" in compile_mission(mission, "aware").facts
    for strategy in ("optimistic", "unaware"):
        facts = compile_mission(mission, strategy).facts
        assert not any(f in facts for f in _LINK_FACTS)


def test_a_mission_with_one_uav_has_no_facts_for_links_between_uavs() -> None:
    mission = _golden_missions()["awkward"]
    assert uav_link_encoding(mission) == "none"
    facts = compile_mission(mission, "aware").facts
    assert not any(f in facts for f in _LINK_FACTS)
    assert "covers(" in facts  # the UAV's links to the base and relays stay


_LATTICE = [(3 * i, 3 * j) for i in range(7) for j in range(7)]
_SCATTERED = [((i * 97) % 401, (i * 211) % 389) for i in range(1, 50)]


@pytest.mark.parametrize(
    ("points", "radio_range", "expected"),
    [
        (_LATTICE, 7, "offsets"),  # a few close x and y values
        (_LATTICE, 30, "offsets"),
        (_SCATTERED, 150, "pairs"),  # distinct coordinates, a long range: many offsets
    ],
)
def test_the_compiler_writes_the_encoding_of_links_that_grounds_fewer_rules(
    points: list[tuple[int, int]], radio_range: int, expected: str
) -> None:
    mission = tiny_mission(
        targets={"t1": points[1]},
        uavs={"u1": "hb", "u2": "hb", "u3": "hb"},
        locations=points,
        radio_range=radio_range,
    )
    assert uav_link_encoding(mission) == expected
    facts = compile_mission(mission, "aware").facts
    assert ("x_near(" in facts) == (expected == "offsets")
    assert ("in_range(" in facts) == (expected == "pairs")


def test_close_x_values_far_apart_in_y_are_counted_not_built(monkeypatch) -> None:
    # 2 000 locations with close x values and y far apart: 2 million pairs of close x
    # values, but no two locations within radio range of each other.
    column = [(i, 500 * i) for i in range(2000)]
    mission = tiny_mission(
        targets={"t1": column[1]}, uavs={"u1": "hb", "u2": "hb"}, locations=column, radio_range=499
    )

    def never(values: list[int], radius: int) -> list[tuple[int, int]]:
        raise AssertionError("the pairs of close values were built")

    monkeypatch.setattr(compiler, "_near_values", never)
    assert uav_link_encoding(mission) == "pairs"
    assert "in_range(" in compile_mission(mission, "aware").facts


def _links_at_start(mission, encoding: str) -> set[tuple[str, str]]:
    facts = [
        line
        for line in compile_mission(mission, "aware").facts.splitlines()
        if not line.startswith(_LINK_FACTS)
    ]
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], "\n".join(facts) + "\n" + uav_link_facts(mission, encoding))
    for module in ("motion.lp", "network.lp"):
        ctl.load(str(module_path(module)))
    ctl.ground([("base", []), ("check", [clingo.Number(0)])])
    links = {
        (symbol_name(a.symbol.arguments[0]), symbol_name(a.symbol.arguments[1]))
        for a in ctl.symbolic_atoms.by_signature("linked", 3)
    }
    return {(u, v) for u, v in links if u in mission.uavs and v in mission.uavs}


@settings(max_examples=40, deadline=None)
@given(
    points=st.lists(
        st.tuples(st.integers(-12, 12), st.integers(-12, 12)), min_size=3, max_size=12, unique=True
    ),
    radio_range=st.integers(0, 9),
    data=st.data(),
)
def test_both_encodings_link_exactly_the_uavs_within_radio_range(points, radio_range, data):
    starts = data.draw(st.lists(st.sampled_from(points), min_size=2, max_size=3))
    uavs = {f"u{i + 1}": p for i, p in enumerate(starts)}
    base = (40, 40)  # out of everyone's range: only links between UAVs
    mission = tiny_mission(
        targets={"t1": points[0]}, uavs=uavs, base=base, locations=points, radio_range=radio_range
    )
    expected = {
        (u, v)
        for u, p in uavs.items()
        for v, q in uavs.items()
        if u < v and squared_distance(p, q) <= radio_range * radio_range
    }
    assert _links_at_start(mission, "pairs") == expected
    assert _links_at_start(mission, "offsets") == expected


@pytest.mark.parametrize(("strategy", "bound"), [("aware", 4), ("optimistic", 4), ("unaware", 8)])
def test_length_bound_from_shortest_paths(strategy: str, bound: int) -> None:
    program = compile_mission(_golden_missions()["line_relay"], strategy)
    assert program.length_bound == bound
    assert f"length_bound({bound})." in program.facts


def test_unreachable_target_has_no_bound_and_fails_every_horizon() -> None:
    mission = tiny_mission(targets={"t1": (9, 9)}, uavs={"u1": "hb"}, move_range=1, horizon=5)
    program = compile_mission(mission)
    assert program.length_bound is None
    assert "length_bound(6)." in program.facts


def test_twins_are_consecutive_uavs_with_the_same_start() -> None:
    mission = tiny_mission(
        targets={"t1": (1, 0)},
        uavs={"a": "hb", "b": (1, 0), "c": "hb", "d": "hb"},
        move_range=1,
    )
    assert twins(mission) == [("a", "c"), ("c", "d")]


def test_staleness_first_runs_every_horizon_in_plain_clingo() -> None:
    facts = compile_mission(_golden_missions()["awkward"]).facts
    assert "#const imax=7." in facts and "#const imin=7." in facts


def test_source_path_in_header_cannot_break_out_of_the_comment() -> None:
    from dataclasses import replace

    mission = replace(_golden_missions()["line_relay"], source="evil\nrelay(x).")
    text = compile_mission(mission).facts
    assert "relay(x)." not in text.splitlines()
