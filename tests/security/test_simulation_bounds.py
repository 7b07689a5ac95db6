"""A simulation has a bounded cost (issue: unbounded simulation).

16 UAVs on a 25-location lattice with horizon 200 used to reach 12.9 GB; two UAVs
with horizon 1000 and the base failing and repairing every step ran for more
than 300 s. Now the first is refused up front with a located E601, and the
agents of the second ground their history and a lookahead bounded by the map,
not the horizon, and stop reasoning once the simulation's work budget is spent.
Nothing here depends on wall-clock time: the assertions are on located errors
and on deterministic counters.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.runtime.conftest import MISSIONS
from uavdsl import limits
from uavdsl.checks.files import load_checked
from uavdsl.cli.root import app
from uavdsl.runtime.reasoning import lookahead
from uavdsl.runtime.simulation import SimulationTooLarge, agent_cells, simulate
from uavdsl.solve.planner import plan_mission

_LATTICE = "waypoints from (0, 0) to (12, 12) step 3\n"


def _mission(tmp_path: Path, uavs: int, horizon: int, events: str) -> Path:
    path = tmp_path / "bounds.mission"
    path.write_text(
        f"mission bounds\nradio range 7\nmove range 3\nhorizon {horizon}\n"
        f"base hb at (0, 0)\ntarget t1 at (12, 12)\n{_LATTICE}"
        + "".join(f"uav u{i} at hb\n" for i in range(1, uavs + 1))
        + events,
        encoding="utf-8",
    )
    return path


def test_sixteen_uavs_to_horizon_200_are_refused_up_front_with_a_located_e601(tmp_path):
    path = _mission(tmp_path, 16, 200, "at step 1: fail hb\n")
    mission = load_checked(path)
    assert agent_cells(mission) > limits.MAX_AGENT_CELLS
    plan = plan_mission(mission, "aware").plan
    with pytest.raises(SimulationTooLarge) as caught:
        simulate(mission, plan)
    (diagnostic,) = caught.value.diagnostics
    assert diagnostic.code == "E601" and "MAX_AGENT_CELLS" in diagnostic.message
    assert (diagnostic.span.file, diagnostic.span.line) == (str(path), 23)  # `uav u16 at hb`


def test_the_cli_reports_the_refusal_as_a_located_error_with_exit_2(tmp_path):
    path = _mission(tmp_path, 16, 200, "at step 1: fail hb\n")
    result = CliRunner().invoke(app, ["simulate", str(path)])
    assert result.exit_code == 2
    assert f"{path}:23:5: E601 the mission is too large to simulate" in result.output
    assert "Traceback" not in result.output


def test_every_bundled_mission_is_within_the_agents_limit():
    for path in sorted(MISSIONS.glob("*.mission")):
        assert agent_cells(load_checked(path)) <= limits.MAX_AGENT_CELLS, path.name


_WORK = 30_000


@pytest.fixture(scope="module")
def flapping(tmp_path_factory):
    """Two UAVs, horizon 1000, the base failing and repairing at every step."""
    events = "".join(f"at step {s}: {'fail' if s % 2 else 'repair'} hb\n" for s in range(1, 1001))
    mission = load_checked(_mission(tmp_path_factory.mktemp("flap"), 2, 1000, events))
    plan = plan_mission(mission, "aware").plan
    return mission, plan, simulate(mission, plan, max_work=_WORK)


def test_a_horizon_of_1000_grounds_the_history_and_a_lookahead_not_the_horizon(flapping):
    mission, _, report = flapping
    reasoned = max(s.step for s in report.steps if any(not d.lost_link for d in s.agents.values()))
    for agent in report.agents.values():
        assert agent.ground_steps <= reasoned + lookahead(mission) + 1 < mission.horizon


def test_once_the_work_budget_is_spent_the_agents_stop_reasoning_and_say_so(flapping):
    mission, plan, report = flapping
    work = sum(a.work for a in report.agents.values())
    # The budget is checked before each step: at most one step's calls go beyond it.
    calls_per_step = 8 * len(mission.uavs)
    one_call = (max(a.ground_steps for a in report.agents.values()) + 1) * 2 * 25
    assert _WORK <= work <= _WORK + calls_per_step * one_call
    notes = [n for a in report.agents.values() for _, n in a.notes]
    assert any("reasoning budget is spent; lost link: returns to the base" in n for n in notes)
    spent = [s for s in report.steps if "u1" in s.agents and s.agents["u1"].lost_link]
    assert spent and all(s.uavs["u1"].status == "lost-link" for s in spent)
    assert report.steps[-1].step == mission.horizon, "the world still runs to the horizon"
    again = simulate(mission, plan, max_work=_WORK)
    assert again.to_dict() == report.to_dict()
