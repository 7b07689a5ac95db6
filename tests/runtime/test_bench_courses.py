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
