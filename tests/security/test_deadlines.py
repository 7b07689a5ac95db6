"""Time limits (issue 14, item 5) and deterministic budgets (docs/asp.md), without timing.

Every test drives a :class:`~uavdsl.solve.budget.Deadline` with a fake clock,
or a conflict budget, so that none depends on how fast or busy the machine is:
the deadline is consulted by every phase of planning; when it fires, in any
phase, the result says so (not optimal, not reproducible); a tiny budget gives
the same unproven plan every time; and every command that plans passes its
limit on, starting from the command's start.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.support.missions import BRIDGE_LINE, line_mission, tiny_mission
from uavdsl.cli.root import app
from uavdsl.solve import NoPlan, plan_mission, planner
from uavdsl.solve.budget import Budget, Deadline

runner = CliRunner()


def _grid(objectives: tuple[str, ...] = ("length", "staleness")):
    return tiny_mission(
        targets={"t1": (2, 2), "t2": (0, 2)},
        uavs={"u1": "hb", "u2": (2, 0)},
        relays={"r1": (1, 0)},
        locations=[(x, y) for x in range(3) for y in range(3) if (x, y) != (1, 1)],
        radio_range=1,
        move_range=1,
        horizon=8,
        objectives=objectives,
    )


class Clock:
    """A clock that only moves when told to (or after ``expire_after`` consultations)."""

    def __init__(self, expire_after: int | None = None) -> None:
        self.now = 0.0
        self.calls = 0
        self.expire_after = expire_after

    def __call__(self) -> float:
        self.calls += 1
        if self.expire_after is not None and self.calls > self.expire_after:
            self.now = 1e6
        return self.now


@pytest.fixture
def anytime(monkeypatch: pytest.MonkeyPatch) -> None:
    """The proof search gives up at once, so the anytime phases (seed, improve) run."""
    monkeypatch.setattr(planner, "PROBE_CONFLICTS", 0)


@pytest.mark.parametrize("order", [("length", "staleness"), ("staleness", "length")])
def test_every_phase_consults_the_deadline(anytime: None, order: tuple[str, ...]) -> None:
    deadline = Deadline(1000.0, clock=Clock())
    result = plan_mission(_grid(order), "aware", deadline=deadline)
    assert result.plan.optimal and not result.stats.timed_out
    for phase in ("compile", "greedy", "ground", "seed", "improve", "search", "tie-break"):
        assert phase in deadline.consulted, (phase, deadline.consulted)


@pytest.mark.parametrize("order", [("length", "staleness"), ("staleness", "length")])
def test_a_deadline_firing_in_any_phase_is_reported_and_never_claims_a_proof(
    anytime: None, order: tuple[str, ...]
) -> None:
    mission = _grid(order)
    consultations = Clock()
    plan_mission(mission, "aware", deadline=Deadline(1000.0, clock=consultations))
    for n in range(consultations.calls):
        deadline = Deadline(1000.0, clock=Clock(expire_after=n))
        try:
            result = plan_mission(mission, "aware", deadline=deadline)
        except NoPlan as exc:
            assert exc.timed_out, n
            assert "not reproducible" in exc.message
            continue
        if result.stats.timed_out:
            assert not result.plan.reproducible
            assert result.plan.to_dict()["reproducible"] is False
            # A proof is kept only if it was complete before the deadline fired.
            assert not result.plan.optimal or result.stats.proven == order
        else:
            assert result.plan.optimal


def test_a_tiny_budget_gives_the_same_unproven_plan_every_time() -> None:
    mission = _grid()
    plans = [plan_mission(mission, "aware", budget=1) for _ in range(2)]
    for result in plans:
        assert not result.plan.optimal
        assert result.stats.budget_exhausted and not result.stats.timed_out
        assert result.plan.reproducible
        assert "reproducible" not in result.plan.to_dict()
    assert plans[0].plan.to_dict() == plans[1].plan.to_dict()


def test_a_zero_budget_still_returns_the_greedy_plan() -> None:
    result = plan_mission(_grid(), "aware", budget=0)
    assert not result.plan.optimal and result.plan.proven == ()
    assert result.plan.metrics.length is not None


def test_the_budget_is_shared_by_every_solve_call() -> None:
    budget = Budget(10_000)
    planner.solve_program(
        planner.compile_mission(_grid(), "aware"), budget=budget, deadline=Deadline(None)
    )
    assert 0 < budget.spent <= 10_000


def test_a_proven_plan_stays_proven_when_the_tie_break_budget_runs_out(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(planner, "TIE_BREAK_CONFLICTS", 0)
    result = plan_mission(_grid(), "aware")
    assert result.plan.optimal and result.stats.proven == ("length", "staleness")
    assert not result.stats.tie_break_proven


def test_plan_starts_its_deadline_before_loading_the_mission(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # Loading "takes" 10 s of a 5 s limit: the planner starts with none left.
    import uavdsl.cli.plan as cli_plan

    clock = Clock()
    made: list[Deadline] = []

    def fake_deadline(seconds: float | None) -> Deadline:
        made.append(Deadline(seconds, clock=clock))
        return made[-1]

    real_load = cli_plan.load_mission

    def slow_load(path: Path):  # type: ignore[no-untyped-def]
        clock.now += 10.0
        return real_load(path)

    monkeypatch.setattr(cli_plan, "Deadline", fake_deadline)
    monkeypatch.setattr(cli_plan, "load_mission", slow_load)
    path = tmp_path / "m.mission"
    path.write_text(BRIDGE_LINE, encoding="utf-8")
    result = runner.invoke(app, ["plan", str(path), "--time-limit", "5", "--format", "json"])
    assert made and made[0].fired
    # No time is left for the search: no plan (exit 1), and the document says
    # the clock decided it.
    assert result.exit_code == 1, result.output
    assert json.loads(result.stdout)["format"] == "uavdsl-no-plan/1"
    assert json.loads(result.stdout)["reproducible"] is False


def test_plan_all_shares_one_deadline_between_the_strategies(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import uavdsl.cli.plan as cli_plan

    seen: list[Deadline] = []
    real = cli_plan.plan_mission

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        seen.append(kwargs["deadline"])
        return real(*args, **kwargs)

    monkeypatch.setattr(cli_plan, "plan_mission", spy)
    path = tmp_path / "m.mission"
    path.write_text(BRIDGE_LINE, encoding="utf-8")
    result = runner.invoke(app, ["plan", str(path), "--strategy", "all", "--time-limit", "60"])
    assert result.exit_code == 0, result.output
    assert len(seen) == 3
    first = seen[0]
    assert first.seconds is not None and first.seconds <= 20.0 + 1e-6
    assert all(d.at is not None and d.at <= seen[0].start + 60.0 for d in seen)


def test_simulate_passes_its_time_limit_to_the_first_plan(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    seen: list[object] = []
    real = planner.plan_mission

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        seen.append(kwargs.get("time_limit"))
        return real(*args, **kwargs)

    monkeypatch.setattr(planner, "plan_mission", spy)
    path = tmp_path / "m.mission"
    path.write_text(BRIDGE_LINE, encoding="utf-8")
    result = runner.invoke(app, ["simulate", str(path), "--time-limit", "3"])
    assert result.exit_code in (0, 1), result.output
    assert seen == [3.0]


def test_render_strategy_passes_its_time_limit_to_the_planner(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    seen: list[object] = []
    real = planner.plan_mission

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        seen.append(kwargs.get("time_limit"))
        return real(*args, **kwargs)

    monkeypatch.setattr(planner, "plan_mission", spy)
    path = tmp_path / "m.mission"
    path.write_text(BRIDGE_LINE, encoding="utf-8")
    out = tmp_path / "m.svg"
    result = runner.invoke(
        app, ["render", str(path), "--strategy", "aware", "--time-limit", "4", "-o", str(out)]
    )
    assert result.exit_code == 0, result.output
    assert seen == [4.0]


def test_anytime_plans_never_claim_a_proof_they_do_not_have(anytime: None) -> None:
    # A budget that stops the search during the neighbourhood search: whatever
    # plan comes back is a real plan, and "optimal" only with a finished proof.
    mission = replace(line_mission(4, targets={"t1": 4}, relays={"r1": 1}), horizon=10)
    for budget in (0, 1, 10, 100, 1000, None):
        result = plan_mission(mission, "aware", budget=budget)
        assert result.plan.optimal == (result.stats.proven == mission.objectives)
        if result.stats.budget_exhausted:
            assert result.plan.reproducible
