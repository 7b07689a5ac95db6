"""The replay benches capture the programs the agents really solve.

``bench/bench_replan.py`` and ``bench/bench_diagnosis.py`` patch the reasoner to
keep its programs; a change of the reasoner's signatures must not break them
silently (a bench is run rarely, a test at every commit).
"""

from __future__ import annotations

from tests.runtime.conftest import bench_module, bundled
from uavdsl.runtime.simulation import simulate


def test_the_replay_benches_keep_the_programs_of_new_plans_and_diagnoses():
    replan, diagnosis = bench_module("bench_replan"), bench_module("bench_diagnosis")
    mission, plan = bundled("relay_failure")
    programs: list = []
    calls: list = []
    with replan._captured(programs), diagnosis._captured(calls):
        report = simulate(mission, plan)
    made = [c.function for a in report.agents.values() for c in a.calls]
    assert "plan_check" in made  # replan.lp also checks plans: those are not kept
    assert 1 <= len(programs) <= made.count("compute_plan")
    assert not any("checking." in p.facts for p in programs)
    assert replan.replay(programs[0], mission, stop_short=True)["cost"]
    assert len(calls) == made.count("explain") + made.count("date") > 0
    again = diagnosis.replay(calls[0], 20_000, "usc,k", ())
    assert again.proved and again.cost is not None


def test_a_plan_replayed_as_the_agents_solve_it_makes_the_calls_the_run_made():
    replan = bench_module("bench_replan")
    mission, plan = bundled("relay_failure")
    programs: list = []
    with replan._captured(programs):
        report = simulate(mission, plan)
    for program in programs[:3]:
        replayed = replan.replay_as_agents(program, mission, plan)
        run = [
            c
            for c in report.agents[program.uav].calls
            if c.function == "compute_plan" and c.step == program.now
        ]
        assert replayed["calls"] == [c.status for c in run]
        assert replayed["conflicts"] == sum(c.conflicts for c in run)
        assert replayed["budget_hits"] == 0 and replayed["cost"]
