"""The simulation loop, its report and its trace."""

from __future__ import annotations

import json

import pytest

from tests.runtime.conftest import bundled
from uavdsl.plan import Metrics, Plan
from uavdsl.runtime.report import trace_lines
from uavdsl.runtime.simulation import PlanMismatch, simulate


def test_the_same_input_gives_the_same_report_byte_for_byte():
    mission, plan = bundled("uav_divert")
    a = json.dumps(simulate(mission, plan, seed=3).to_dict(), sort_keys=True)
    b = json.dumps(simulate(mission, plan, seed=3).to_dict(), sort_keys=True)
    assert a == b


def test_a_failed_mission_is_reported_not_raised():
    mission, plan = bundled("uav_abort")
    report = simulate(mission, plan, replan=False)
    assert not report.success
    assert report.metrics.length is None
    assert report.steps[-1].step == mission.horizon


def test_the_simulation_stops_when_the_base_has_every_picture():
    mission, plan = bundled("relay_repair")
    report = simulate(mission, plan)
    assert report.success and report.steps[-1].step == report.metrics.length


def test_reports_metrics_next_to_the_plans_prediction():
    mission, plan = bundled("uav_abort")
    d = simulate(mission, plan).to_dict()
    assert d["predicted"]["length"] == plan.metrics.length
    assert set(d["metrics"]) == {"length", "staleness", "targets"}
    assert d["agents"]["u1"]["explanations"][0]["hypotheses"] == ["aborted(u2)"]
    assert len(d["steps"]) == d["metrics"]["length"] + 1


def test_a_plan_for_another_mission_is_refused():
    mission, plan = bundled("uav_abort")
    other = Plan("elsewhere", "aware", True, plan.paths, Metrics({}, None))
    with pytest.raises(PlanMismatch):
        simulate(mission, other)


def test_the_trace_follows_the_documented_format():
    mission, plan = bundled("blocked_corridor")
    report = simulate(mission, plan)
    lines = [json.loads(line) for line in trace_lines(report)]
    header, steps, summary = lines[0], lines[1:-1], lines[-1]
    assert header["format"] == "uavdsl-trace/1"
    assert header["plan"]["u1"][0] == list(mission.position["u1"])
    assert [s["step"] for s in steps] == list(range(len(steps)))
    assert steps[2]["events"] == [{"kind": "block", "pair": [[6, 3], [9, 3]], "subjects": []}]
    noted = [s for s in steps if s["agents"]]
    assert noted and noted[0]["agents"]["u1"]["explanation"] == ["block((6,3),(9,3))"]
    assert noted[0]["agents"]["u1"]["replanned"] is True
    assert summary == {
        "summary": {
            "success": True,
            "reproducible": True,
            **{k: report.to_dict()["metrics"][k] for k in ("length", "staleness", "targets")},
        }
    }
    for line in trace_lines(report):
        assert line == line.rstrip() and list(json.loads(line)) == sorted(json.loads(line))
