"""The family bench's ``--against``: a run's course, all but its times, compared across runs.

The conflict budgets make a run's course the same on any machine; the comparison is
how a rerun shows it (docs/performance.md), so it must tell a changed course from a
changed time.
"""

from __future__ import annotations

from tests.runtime.conftest import bench_module


def _run(seed: int, shared: bool, **fields: object) -> dict[str, object]:
    row: dict[str, object] = {
        "mission": "4u/8t/144l",
        "seed": seed,
        "share_plans": shared,
        "wall_s": 10.0,
        "cpu_s": 14.0,
        "calls": 213,
        "budget_hits": 0,
        "length": 27,
        "reproducible": True,
    }
    row.update(fields)
    return row


def test_times_alone_leave_a_course_the_same_and_any_other_field_changes_it():
    compare = bench_module("bench_agents").compare_courses
    earlier = [_run(7, True), _run(8, False, budget_hits=0, reproducible=False), _run(9, True)]
    now = [
        _run(7, True, wall_s=2.0, cpu_s=3.1),
        _run(8, False, budget_hits=1),
        _run(9, False),  # not in the earlier file: not counted
    ]
    same, differ = compare(earlier, now)
    assert same == 1
    assert differ == [
        "4u/8t/144l seed 8 not shared: budget_hits 0 -> 1, reproducible False -> True"
    ]


def test_the_runs_on_the_same_course_measure_the_machine_and_the_others_the_change():
    cpu_against = bench_module("bench_agents").cpu_against
    earlier = [_run(7, True, cpu_s=10.0), _run(8, True, cpu_s=30.0), _run(9, True, cpu_s=20.0)]
    now = [
        _run(7, True, cpu_s=8.0),  # the same course, on a machine 0.8 times as slow
        _run(8, True, cpu_s=24.0, length=28),
        _run(9, True, cpu_s=20.0, calls=250),
        _run(10, True, cpu_s=1.0),  # not in the earlier file: not counted
    ]
    drift, changed = cpu_against(earlier, now)
    assert drift == 0.8
    assert changed == 44.0 / 50.0  # 1.1 times the CPU once divided by the drift


def test_without_runs_of_one_kind_its_ratio_is_none():
    cpu_against = bench_module("bench_agents").cpu_against
    earlier = [_run(7, True, cpu_s=10.0)]
    assert cpu_against(earlier, [_run(7, True, cpu_s=12.0)]) == (1.2, None)
    assert cpu_against(earlier, [_run(7, True, cpu_s=12.0, length=30)]) == (None, 1.2)


def test_the_slowest_agent_of_each_step_bounds_the_calls_on_any_number_of_threads():
    from types import SimpleNamespace

    from uavdsl.runtime.reasoning import CallStats

    def agent(*calls: tuple[int, float]) -> SimpleNamespace:
        return SimpleNamespace(calls=[CallStats("unexpected", s, t, "sat") for s, t in calls])

    # step 7: u1 2.0 + 0.5 against u2 1.0; step 8: u2 alone, 0.25; step 9: 0.5 each
    report = SimpleNamespace(
        agents={
            "u1": agent((7, 2.0), (7, 0.5), (9, 0.5)),
            "u2": agent((7, 1.0), (8, 0.25), (9, 0.5)),
        }
    )
    assert bench_module("bench_agents").slowest_turns(report) == {
        7: ("u1", 2.5),
        8: ("u2", 0.25),
        9: ("u2", 0.5),  # a tie goes to the later name, so the choice is stable
    }
