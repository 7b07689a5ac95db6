"""The lost-link behaviour: a UAV whose radio is down returns to the base (default) or holds."""

from __future__ import annotations

from pathlib import Path

from uavdsl.checks.files import load_checked
from uavdsl.runtime.report import trace_lines
from uavdsl.runtime.simulation import simulate
from uavdsl.solve.planner import plan_mission

_MISSION = """\
mission ll
radio range 7
move range 3
horizon 20
{lost}
base hb at (0, 0)
target t1 at (12, 0)
waypoints from (0, 0) to (12, 0) step 3
uav u1 at hb
at step 2: fail u1
{repair}
"""


def _run(tmp_path: Path, lost: str = "", repair: str = ""):
    path = tmp_path / "ll.mission"
    path.write_text(_MISSION.format(lost=lost, repair=repair), encoding="utf-8")
    mission = load_checked(path)
    return mission, simulate(mission, plan_mission(mission, "aware").plan)


def test_the_default_is_return_and_the_statement_sets_it(tmp_path: Path):
    assert _run(tmp_path)[0].lost_link == "return"
    assert _run(tmp_path, "lost link hold")[0].lost_link == "hold"


def test_with_its_radio_down_a_uav_returns_to_the_base_and_is_reported_lost_link(tmp_path: Path):
    mission, report = _run(tmp_path)
    u1 = [s.uavs["u1"] for s in report.steps]
    assert [r.status for r in u1[:2]] == ["active", "active"]
    assert {r.status for r in u1[2:]} == {"lost-link"}
    assert u1[-1].at == mission.position["hb"]
    decisions = [s.agents["u1"] for s in report.steps[2:]]
    assert {d.lost_link for d in decisions} == {"return"}
    assert "lost link: returns to the base" in (decisions[0].note or "")
    step = report.steps[3].to_dict()
    assert step["uavs"]["u1"]["status"] == "lost-link"
    assert step["agents"]["u1"]["lost_link"] == "return"
    assert not report.success


def test_lost_link_hold_stays_where_the_radio_went_down(tmp_path: Path):
    _, report = _run(tmp_path, "lost link hold")
    where = {s.uavs["u1"].at for s in report.steps[2:]}
    assert where == {report.steps[2].uavs["u1"].at}
    assert report.steps[-1].agents["u1"].lost_link == "hold"


def test_when_the_radio_works_again_the_uav_replans_and_completes_the_mission(tmp_path: Path):
    _, report = _run(tmp_path, repair="at step 5: repair u1")
    statuses = [s.uavs["u1"].status for s in report.steps]
    assert statuses[2:5] == ["lost-link"] * 3
    assert "lost-link" not in statuses[5:]
    resumed = report.steps[5].agents["u1"]
    assert resumed.replanned and "its radio works again" in (resumed.note or "")
    assert report.success
    assert any('"lost-link"' in line for line in trace_lines(report))


def test_an_agent_that_finds_no_plan_follows_the_lost_link_behaviour_until_it_has_one():
    from tests.runtime.conftest import bundled

    mission, plan = bundled("uav_divert")
    report = simulate(mission, plan, conflicts=1)  # too small a budget for any first plan
    u2 = [(s.step, s.agents["u2"]) for s in report.steps if "u2" in s.agents]
    step, first = next((n, d) for n, d in u2 if d.lost_link)
    assert "no plan found; lost link: returns to the base" in (first.note or "")
    assert first.replanned and report.agents["u2"].plans[-1].fallback
    assert report.steps[step].uavs["u2"].status == "lost-link"
