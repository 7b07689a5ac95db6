"""Missions too large to plan are refused, with the numbers and a suggestion, up front."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from tests.support.missions import line_mission, tiny_mission
from uavdsl import limits
from uavdsl.cli import app
from uavdsl.compile import ProgramTooLarge, compile_mission
from uavdsl.compile.size import check_program_size, position_cells, radio_pairs
from uavdsl.solve import NoPlan, plan_mission


def grid_mission(side: int, *, radio_range: int = 7, horizon: int = 8):
    """A ``side`` x ``side`` lattice one unit apart: many locations within radio range."""
    points = [(x, y) for x in range(side) for y in range(side)]
    return tiny_mission(
        targets={"t1": (side - 1, side - 1)},
        uavs={"u1": "hb"},
        locations=points,
        radio_range=radio_range,
        move_range=1,
        horizon=horizon,
    )


def test_radio_pairs_counts_ordered_pairs_of_distinct_locations_in_range() -> None:
    mission = line_mission(4, targets={"t1": 4}, radio_range=1)  # x = 0..4, one apart
    assert radio_pairs(mission) == 2 * 4


def test_position_cells_count_only_locations_reachable_by_each_step() -> None:
    # A UAV at x = 0 on a line of 5: it can be at 1, 2, 3 locations at steps 0, 1, 2.
    mission = line_mission(4, targets={"t1": 4}, horizon=2)
    assert position_cells(mission) == 1 + 2 + 3


def test_a_small_mission_is_within_the_limits() -> None:
    size = check_program_size(line_mission(4, targets={"t1": 4}))
    assert size.radio_pairs == 8 and size.position_cells > 0


def test_too_many_radio_pairs_is_refused_before_compiling() -> None:
    mission = grid_mission(120)  # 14,400 locations, ~150 others within radio range 7 each
    with pytest.raises(ProgramTooLarge, match="MAX_RADIO_PAIRS") as caught:
        compile_mission(mission)
    assert "coarser" in caught.value.suggestion


def test_too_many_positions_up_to_the_horizon_is_refused(monkeypatch) -> None:
    monkeypatch.setattr("uavdsl.compile.size.MAX_POSITION_CELLS", 50)
    mission = grid_mission(6, radio_range=1, horizon=20)
    with pytest.raises(ProgramTooLarge, match="positions up to horizon 20"):
        compile_mission(mission)


def test_the_planner_reports_a_refused_program_as_no_plan_with_the_suggestion() -> None:
    with pytest.raises(NoPlan) as caught:
        plan_mission(grid_mission(120))
    assert "too large to plan" in caught.value.message
    assert caught.value.suggestion
    assert caught.value.stats.solve_calls == 0


def test_the_plan_command_says_the_mission_is_too_large(tmp_path) -> None:
    side = 300  # lattice coordinates 0..300 step 1: 90,601 locations, legal for the front end
    assert (side + 1) ** 2 <= limits.MAX_LOCATIONS
    path = tmp_path / "huge.mission"
    path.write_text(
        "mission huge\nradio range 7\nmove range 3\nbase hb at (0, 0)\n"
        f"target t1 at ({side}, 0)\nuav u1 at hb\n"
        f"waypoints from (0, 0) to ({side}, {side}) step 1\n",
        encoding="utf-8",
    )
    result = CliRunner().invoke(app, ["plan", str(path), "--time-limit", "5"])
    assert result.exit_code == 1
    assert "too large to plan" in result.output
    assert "Traceback" not in result.output
