"""The summary: the counting rule, paired changes against the two baselines, seeded intervals."""

from __future__ import annotations

from uavdsl.evaluate.summary import COUNTING_RULE, Arm, format_summary, summarize


def _row(mission: str, strategy: str, replan: bool, length: int | None, staleness: int | None,
         status: str = "ok", seed: int = 0) -> dict:  # fmt: skip
    return {
        "mission": mission,
        "strategy": strategy,
        "seed": seed,
        "replan": replan,
        "network": "ideal",
        "status": status,
        "length": length,
        "staleness": staleness,
        "success": length is not None,
        "predicted_length": None,
        "predicted_staleness": None,
    }


def _arm(summary, strategy: str, replan: bool = True):
    return next(a for a in summary.arms if a.arm == Arm(strategy, replan))


def test_missing_plans_and_failed_runs_count_as_failures_but_not_in_the_means() -> None:
    rows = [
        _row("m1", "aware", True, 10, 4),
        _row("m2", "aware", True, None, None),  # the mission failed in simulation
        _row("m3", "aware", True, None, None, status="no-plan"),
        _row("m4", "aware", True, 20, 6),
    ]
    aware = _arm(summarize(rows), "aware")
    assert (aware.runs, aware.successes, aware.no_plan) == (4, 2, 1)
    assert aware.success_rate == 0.5
    assert (aware.length_mean, aware.staleness_median) == (15.0, 5.0)


def test_changes_are_paired_by_mission_and_seed_over_the_pairs_where_both_succeeded() -> None:
    rows = []
    for i in range(10):
        rows.append(_row(f"m{i}", "aware", True, 8, 1))
        rows.append(_row(f"m{i}", "unaware", True, 10, 4))
        rows.append(_row(f"m{i}", "unaware", False, 10 if i else None, 4 if i else None))
    aware = _arm(summarize(rows), "aware")
    changes = {(c.baseline, c.metric): c for c in aware.changes}
    hybrid = changes[("hybrid", "length")]
    assert hybrid.pairs == 10 and round(hybrid.change, 6) == -0.2
    assert changes[("blind", "staleness")].pairs == 9  # m0's blind run failed
    assert round(changes[("blind", "staleness")].change, 6) == -0.75
    # Every pair has the same ratio: the interval collapses onto the estimate.
    assert round(hybrid.low, 6) == round(hybrid.high, 6) == -0.2


def test_the_interval_covers_the_estimate_and_is_the_same_for_the_same_rows() -> None:
    rows = []
    for i in range(12):
        rows.append(_row(f"m{i}", "aware", True, 8 + i % 3, i % 4))
        rows.append(_row(f"m{i}", "unaware", True, 10 + i % 5, 3 + i % 2))
    first = _arm(summarize(rows), "aware").changes[0]
    again = _arm(summarize(list(reversed(rows))), "aware").changes[0]
    assert first == again
    assert first.low < first.change < first.high


def test_the_printed_summary_states_the_counting_rule_and_names_both_baselines() -> None:
    rows = [_row("m1", "aware", True, 8, 1), _row("m1", "unaware", True, 10, 2),
            _row("m1", "unaware", False, 12, 3)]  # fmt: skip
    text = format_summary(summarize(rows))
    assert COUNTING_RULE in text
    assert "unaware (hybrid)" in text and "unaware (blind)" in text
    assert "baseline" in text


def test_the_plans_predictions_are_compared_once_per_mission() -> None:
    rows = []
    for i in range(5):
        for seed in (0, 1):
            for strategy, predicted in (("aware", (6, 1)), ("unaware", (10, 4))):
                row = _row(f"m{i}", strategy, True, 9, 2, seed=seed)
                row["predicted_length"], row["predicted_staleness"] = predicted
                rows.append(row)
    [(strategy, length, staleness)] = summarize(rows).plans
    assert strategy == "aware" and length.pairs == 5
    assert round(length.change, 6) == -0.4 and round(staleness.change, 6) == -0.75


def test_the_runs_line_counts_the_runs_that_depend_on_the_machine_or_met_their_budget() -> None:
    rows = [_row(f"m{i}", "aware", True, 8, 1) for i in range(4)]
    assert format_summary(summarize(rows)).splitlines()[0] == "4 runs"
    rows[0].update(reproducible=False, budget_hits=0)
    rows[1].update(reproducible=True, budget_hits=3)
    rows[2].update(reproducible=False, budget_hits=1)
    summary = summarize(rows)
    assert (summary.not_reproducible, summary.budget_stopped) == (2, 2)
    assert format_summary(summary).splitlines()[0] == (
        "4 runs; 2 not reproducible (a wall-clock limit fired); "
        "2 with reasoning calls stopped by their conflict budget (--budget)"
    )
