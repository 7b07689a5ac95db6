"""The semantic checks: a Mission built as docs/language.md says, and errors located precisely."""

from __future__ import annotations

import pytest

from uavdsl import limits
from uavdsl.checks.files import CheckedMissionError, load_checked
from uavdsl.checks.resolve import CheckResult, check, check_statements
from uavdsl.diagnostics import Diagnostic, MissionError, Severity, Span
from uavdsl.grammar.loader import load_text

HEAD = "mission m\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\n"
BASIC = HEAD + "uav u1 at hb\n"

PAPER_EXAMPLE = """\
mission relay_failure
  "Two UAVs, three targets, relays failing at step 6"
radio range 7
move range 3
base hb at (0, 0)
relay r1 at (0, 6)
relay r2 at (6, 0)
target t1 at (12, 21)
waypoint w1 at (9, 9)
waypoints from (0, 0) to (21, 21) step 3
uav u1 at hb
uav u2 at (0, 0)
link w1 -- (12, 12)
nofly (3, 3) -- (3, 0)
at step 9: abort u2
at step 6: fail r2, r1
at step 6: repair hb
at step 2: fail hb
"""


def run(text: str) -> CheckResult:
    return check(load_text(text, "m.mission"))


def codes(text: str) -> list[str]:
    return [d.code for d in run(text).diagnostics]


def only(text: str, code: str) -> Diagnostic:
    found = [d for d in run(text).diagnostics if d.code == code]
    assert len(found) == 1, run(text).diagnostics
    return found[0]


def test_the_paper_example_becomes_a_mission_with_its_defaults() -> None:
    m = run(PAPER_EXAMPLE).mission
    assert m is not None
    assert (m.name, m.description) == (
        "relay_failure",
        "Two UAVs, three targets, relays failing at step 6",
    )
    assert (m.radio_range, m.move_range, m.sensing_range, m.horizon) == (7, 3, 3, 50)
    assert m.objectives == ("length", "staleness")
    assert (m.base, m.relays, m.targets, m.uavs, m.waypoints) == (
        "hb",
        ("r1", "r2"),
        ("t1",),
        ("u1", "u2"),
        ("w1",),
    )
    assert m.position["u1"] == m.position["u2"] == (0, 0)
    assert m.position["w1"] == (9, 9)


def test_plans_are_shared_only_with_a_share_plans_statement() -> None:
    without, shared = run(BASIC).mission, run(BASIC + "share plans\n").mission
    assert without is not None and shared is not None
    assert (without.share_plans, shared.share_plans) == (False, True)


def test_named_waypoints_and_lattice_points_merge_by_coordinates() -> None:
    m = run(PAPER_EXAMPLE).mission
    assert m is not None
    # the lattice has 8 x 8 points; r1, r2, hb, w1 lie on it, t1 at (12, 21) too
    assert len(m.locations) == 64
    assert m.locations == tuple(sorted(m.locations))


def test_lattices_are_inclusive_and_off_lattice_objects_add_locations() -> None:
    m = run(HEAD + "uav u1 at hb\nwaypoints from (1, 1) to (7, 4) step 3\n").mission
    assert m is not None
    assert m.locations == ((0, 0), (1, 1), (1, 4), (3, 0), (4, 1), (4, 4), (7, 1), (7, 4))


def test_link_and_nofly_pairs_are_ordered_smaller_point_first() -> None:
    m = run(PAPER_EXAMPLE).mission
    assert m is not None
    assert m.links == frozenset({((9, 9), (12, 12))})
    assert m.nofly == frozenset({((3, 0), (3, 3))})
    assert (3, 0) not in m.neighbours[(3, 3)]


def test_events_are_sorted_by_step_with_ties_in_source_order() -> None:
    m = run(PAPER_EXAMPLE).mission
    assert m is not None
    assert [(e.step, e.kind, e.subjects) for e in m.events] == [
        (2, "fail", ("hb",)),
        (6, "fail", ("r2", "r1")),
        (6, "repair", ("hb",)),
        (9, "abort", ("u2",)),
    ]


def test_divert_and_block_events_resolve_their_places() -> None:
    m = run(BASIC + "at step 1: divert u1 to t1\nat step 2: block t1 -- hb\n").mission
    assert m is not None
    assert m.events[0].place == (3, 0)
    assert m.events[1].pair == ((0, 0), (3, 0))


def test_an_explicit_sensing_range_horizon_and_objective_order_are_kept() -> None:
    m = run(BASIC + "sensing range 2\nhorizon 12\noptimize staleness\n").mission
    assert m is not None
    assert (m.sensing_range, m.horizon, m.objectives) == (2, 12, ("staleness", "length"))


def test_spans_point_at_the_declared_names() -> None:
    m = run(BASIC).mission
    assert m is not None
    assert m.spans["t1"] == Span("m.mission", 5, 8, 5, 10)
    assert m.spans["u1"] == Span("m.mission", 6, 5, 6, 7)


def test_no_mission_is_built_when_there_is_an_error() -> None:
    result = run(BASIC + "uav u2 at nowhere\n")
    assert result.mission is None
    assert [d.code for d in result.errors] == ["E102"]


def test_an_unknown_name_suggests_the_closest_declared_one() -> None:
    d = only(HEAD + "uav u1 at bh\n", "E102")
    assert d.help == "did you mean `hb`?"


def test_a_duplicate_name_has_a_note_at_the_first_declaration() -> None:
    d = only(BASIC + "relay t1 at (0, 3)\n", "E101")
    assert d.notes == (("`t1` first declared here", Span("m.mission", 5, 8, 5, 10)),)


def test_a_misplaced_mission_statement_notes_where_the_file_starts() -> None:
    d = only("radio range 7\n" + BASIC.replace("radio range 7\n", ""), "E201")
    assert (d.span.line, d.notes[0][1].line) == (2, 1)


def test_a_bad_lattice_end_suggests_the_reachable_ends() -> None:
    d = only(BASIC + "waypoints from (0, 0) to (10, 8) step 3\n", "E302")
    assert d.help == "end the lattice at (9, 6) or (12, 9)"


def test_a_placement_cycle_is_reported_once_with_notes_at_the_others() -> None:
    d = only(BASIC + "relay a at b\nrelay b at c\nrelay c at a\n", "E402")
    assert d.span.line == 7
    assert [s.line for _, s in d.notes] == [8, 9]


def test_a_huge_lattice_is_refused_from_its_bounds_without_building_it() -> None:
    text = BASIC + "waypoints from (-1000000, -1000000) to (1000000, 1000000) step 1\n"
    d = only(text, "E601")
    assert "4000004000001 locations" in d.message


def test_overlapping_lattices_count_each_location_once(monkeypatch) -> None:
    monkeypatch.setattr(limits, "MAX_LOCATIONS", 100)
    twice = "waypoints from (0, 0) to (27, 27) step 3\n" * 2
    assert codes(BASIC + twice) == []  # 100 locations, not 200


def test_disjoint_lattices_beyond_the_location_limit_are_refused(monkeypatch) -> None:
    monkeypatch.setattr(limits, "MAX_LOCATIONS", 100)
    text = (
        BASIC + "waypoints from (0, 0) to (27, 27) step 3\nwaypoints from (1, 1) to (4, 4) step 3\n"
    )
    d = only(text, "E601")
    assert d.span.line == 8


def test_more_uavs_than_the_limit_are_refused_at_the_first_extra_one(monkeypatch) -> None:
    monkeypatch.setattr(limits, "MAX_UAVS", 2)
    d = only(BASIC + "uav u2 at hb\nuav u3 at hb\nuav u4 at hb\n", "E601")
    assert d.span.line == 8


def test_more_statements_than_the_limit_are_refused(monkeypatch) -> None:
    monkeypatch.setattr(limits, "MAX_STATEMENTS", 5)
    d = only(BASIC, "E601")
    assert d.span.line == 6


def test_semantic_checks_are_skipped_after_a_loader_error() -> None:
    result = run(BASIC + "relay r1 at (0, 6\n")
    assert result.mission is None
    assert {d.code for d in result.diagnostics} <= {f"E0{n:02d}" for n in range(100)}


def test_diagnostics_are_sorted_by_position() -> None:
    diags = run(HEAD + "uav u2 at zz\nuav u1 at yy\nrelay hb at (9, 9)\n").diagnostics
    keys = [d.sort_key() for d in diags]
    assert keys == sorted(keys) and len(keys) == 3


def test_every_semantic_diagnostic_is_an_error() -> None:
    diags = run("radio range 0\n" + HEAD + "uav u1 at (5, 5)\nhorizon 2000\n").diagnostics
    assert diags and all(d.severity is Severity.ERROR for d in diags)


def test_check_statements_checks_an_ast_built_in_memory() -> None:
    statements = load_text(BASIC, "x.mission").statements
    result = check_statements("x.mission", statements)
    assert result.mission is not None and result.mission.source == "x.mission"


def test_load_checked_returns_the_mission(tmp_path) -> None:
    path = tmp_path / "m.mission"
    path.write_text(BASIC, encoding="utf-8")
    assert load_checked(path).targets == ("t1",)


def test_load_checked_raises_with_every_error_and_the_sources(tmp_path) -> None:
    path = tmp_path / "m.mission"
    path.write_text(HEAD + "uav u1 at zz\nrelay t1 at (0, 3)\n", encoding="utf-8")
    with pytest.raises(MissionError) as info:
        load_checked(path)
    assert isinstance(info.value, CheckedMissionError)
    assert [d.code for d in info.value.diagnostics] == ["E102", "E101"]
    assert info.value.sources[str(path)].startswith("mission m")


def test_load_checked_reports_a_missing_file_as_a_mission_error(tmp_path) -> None:
    with pytest.raises(MissionError) as info:
        load_checked(tmp_path / "absent.mission")
    assert info.value.diagnostics[0].is_error
