"""``uavdsl simulate`` through the real Typer app: formats, trace, exit codes."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from uavdsl.cli.root import app

MISSIONS = Path(__file__).resolve().parents[2] / "missions"
runner = CliRunner()


def test_text_narrative_and_exit_0_on_success():
    r = runner.invoke(app, ["simulate", str(MISSIONS / "blocked_corridor.mission")])
    assert r.exit_code == 0, r.output
    assert "u1's move was refused" in r.output
    assert "explains it by block((6,3),(9,3))" in r.output
    assert "mission succeeded" in r.output
    assert "plan (predicted)" in r.output


def test_no_replan_fails_with_exit_1():
    r = runner.invoke(app, ["simulate", str(MISSIONS / "blocked_corridor.mission"), "--no-replan"])
    assert r.exit_code == 1
    assert "mission FAILED" in r.output


def test_json_report_and_trace(tmp_path):
    trace = tmp_path / "run.jsonl"
    r = runner.invoke(
        app,
        [
            "simulate",
            str(MISSIONS / "uav_abort.mission"),
            "--format",
            "json",
            "--trace",
            str(trace),
        ],
    )
    assert r.exit_code == 0, r.output
    doc = json.loads(r.output)
    assert doc["success"] is True
    assert doc["agents"]["u1"]["explanations"][0]["hypotheses"] == ["aborted(u2)"]
    lines = trace.read_text().splitlines()
    assert json.loads(lines[0])["format"] == "uavdsl-trace/1"
    assert "summary" in json.loads(lines[-1])


def test_jobs_change_nothing_in_the_report_and_must_be_at_least_one(tmp_path):
    plan_file = tmp_path / "plan.json"
    mission = str(MISSIONS / "uav_abort.mission")
    r = runner.invoke(app, ["plan", mission, "--format", "json"])
    assert r.exit_code == 0, r.output
    plan_file.write_text(r.output)
    runs = [
        runner.invoke(app, ["simulate", mission, "--plan", str(plan_file), "--format", "json", *j])
        for j in (["--jobs", "1"], ["-j", "2"])
    ]
    assert [r.exit_code for r in runs] == [0, 0], runs[0].output
    assert runs[0].output == runs[1].output
    r = runner.invoke(app, ["simulate", mission, "--jobs", "0"])
    assert r.exit_code == 2
    assert "--jobs" in r.output


def test_yaml_report_with_a_plan_file(tmp_path):
    plan_file = tmp_path / "plan.json"
    r = runner.invoke(app, ["plan", str(MISSIONS / "relay_repair.mission"), "--format", "json"])
    assert r.exit_code == 0, r.output
    plan_file.write_text(r.output)
    r = runner.invoke(
        app,
        [
            "simulate",
            str(MISSIONS / "relay_repair.mission"),
            "--plan",
            str(plan_file),
            "--format",
            "yaml",
        ],
    )
    assert r.exit_code == 0, r.output
    assert yaml.safe_load(r.output)["success"] is True


def test_a_bad_mission_file_exits_2_with_diagnostics(tmp_path):
    bad = tmp_path / "bad.mission"
    bad.write_text("mission bad\nradio range 0\n")
    r = runner.invoke(app, ["simulate", str(bad)])
    assert r.exit_code == 2
    assert "bad.mission:" in r.output


def test_a_malformed_plan_exits_2(tmp_path):
    plan_file = tmp_path / "plan.json"
    plan_file.write_text('{"format": "nope"}')
    r = runner.invoke(
        app, ["simulate", str(MISSIONS / "relay_repair.mission"), "--plan", str(plan_file)]
    )
    assert r.exit_code == 2
    assert "not a plan document" in r.output


@pytest.fixture(scope="module")
def relay_failure_story() -> str:
    # A generous wall-clock limit, so that a busy machine cannot stop a reasoning call
    # (which the story would rightly tell, in one more line).
    mission = str(MISSIONS / "relay_failure.mission")
    r = runner.invoke(app, ["simulate", mission, "--time-limit", "30"])
    assert r.exit_code == 0, r.output
    return r.output


def test_the_paper_s_story_fits_on_one_screen(relay_failure_story):
    assert len(relay_failure_story.splitlines()) <= 40, relay_failure_story
    assert max(len(line) for line in relay_failure_story.splitlines()) <= 120
    assert "obs(" not in relay_failure_story
    assert re.search(r"^steps 0-\d+: ", relay_failure_story, re.M)  # quiet steps folded


def test_the_paper_s_story_tells_its_five_behaviours_in_words(relay_failure_story):
    out = relay_failure_story
    # The planner picks which twin flies to the targets: u1 is the one that takes t1.
    u1 = re.search(r"(\w+) takes t1", out).group(1)
    u2 = next(u for u in ("u1", "u2") if u != u1)
    # 1. u2 bridges u1's first picture home.
    assert f"the base receives t1 from {u1} through {u2}" in out
    # 2. u2 takes the second picture over and brings it back into the relays' reach.
    assert f"{u1} passes t2 to {u2}" in out and f"the base receives t2 from {u2}" in out
    # 3. The relays fail; u2 notices, explains it by exactly the three, replans south.
    assert "relays r5-r7 fail" in out
    noticed = f"{u2} lost contact with hb and r1-r7; explains it by break(r5), break(r6), break(r7)"
    assert noticed in out
    assert f"{u2} replans: back to r4's range" in out
    # 4. u1 at the meeting point finds u2 missing and explains it by u2 having aborted.
    assert re.search(rf"{u1} lost contact with .*does not see {u2} at \(18, 18\)", out)
    assert f"explains it by aborted({u2})" in out
    # 5. They meet unexpectedly, share the last picture, and the mission succeeds.
    assert f"{u1} passes t3 to {u2}" in out
    assert "the base receives t3" in out
    assert "mission succeeded: the base has every picture at step" in out


def test_verbose_adds_the_raw_observations_and_every_call_s_statistics():
    r = runner.invoke(app, ["simulate", str(MISSIONS / "uav_abort.mission"), "-v"])
    assert r.exit_code == 0, r.output
    assert "    obs(" in r.output
    assert re.search(r"u1 calls at step 0: reality check sat \(\d+ ms", r.output)
    assert re.search(r"reality check sat \(\d+ ms\), plan check sat \(\d+ ms", r.output)


def test_quiet_prints_the_outcome_only():
    mission = str(MISSIONS / "uav_abort.mission")
    r = runner.invoke(app, ["simulate", mission, "--quiet"])
    assert r.exit_code == 0, r.output
    (line,) = r.output.splitlines()
    assert re.fullmatch(
        r"mission succeeded: the base has every picture at step \d+ \(the plan promised 6\)", line
    )
    # The same outcome line as the whole story ends with, and nothing else.
    full = runner.invoke(app, ["simulate", mission]).output.splitlines()
    assert line in full


def test_a_plan_of_another_mission_is_the_same_coded_error_as_in_render(tmp_path):
    plan_file = tmp_path / "plan.json"
    r = runner.invoke(app, ["plan", str(MISSIONS / "bridge.mission"), "--format", "json"])
    plan_file.write_text(r.output)
    args = [str(MISSIONS / "fly_home.mission"), "--plan", str(plan_file)]
    simulated = runner.invoke(app, ["simulate", *args])
    rendered = runner.invoke(app, ["render", *args, "-o", str(tmp_path / "map.svg")])
    assert simulated.exit_code == rendered.exit_code == 2
    expected = f"{plan_file}:1:1: E902 the plan is for mission 'bridge', not 'fly_home'"
    assert simulated.output.splitlines()[0] == expected
    assert rendered.output.splitlines()[0] == expected


def test_a_hypothesis_repeated_over_steps_is_told_once_with_its_count():
    # On the lossy link u1 waits while t1 fails to get through: the same lost
    # transfer is hypothesized at every step of the wait.
    r = runner.invoke(app, ["simulate", str(MISSIONS / "net_lossy_link.mission")])
    assert r.exit_code == 0, r.output
    assert "explains it by lost_transfer(hb,t1) at 3 steps" in r.output
    assert "lost_transfer(hb,t1), lost_transfer(hb,t1)" not in r.output


def test_share_plans_in_the_file_or_on_the_command_line_and_its_override(tmp_path):
    source = (MISSIONS / "relay_failure.mission").read_text(encoding="utf-8")
    shared = tmp_path / "shared.mission"
    shared.write_text(source + "\nshare plans\n", encoding="utf-8")
    r = runner.invoke(app, ["simulate", str(shared)])
    assert r.exit_code == 0, r.output
    assert "replanning agents sharing their plans" in r.output.splitlines()[0]
    assert "u2 hears u1's plan of step" in r.output
    r = runner.invoke(app, ["simulate", str(shared), "--no-share-plans", "--format", "json"])
    assert r.exit_code == 0, r.output
    assert json.loads(r.output)["share_plans"] is False
    r = runner.invoke(
        app,
        ["simulate", str(MISSIONS / "relay_failure.mission"), "--share-plans", "--format", "json"],
    )
    report = json.loads(r.output)
    assert report["share_plans"] is True
    assert any("heard" in a for step in report["steps"] for a in step["agents"].values())


def test_the_budget_is_the_conflicts_of_each_reasoning_call_and_the_report_says_which():
    mission = str(MISSIONS / "uav_divert.mission")
    default = json.loads(runner.invoke(app, ["simulate", mission, "--format", "json"]).output)
    assert default["budget"] == 20_000
    assert all(a["budget_hits"] == 0 for a in default["agents"].values())
    r = runner.invoke(app, ["simulate", mission, "--budget", "1", "--format", "json"])
    tight = json.loads(r.output)
    assert tight["budget"] == 1 and tight["reproducible"] is True
    hits = sum(a["budget_hits"] for a in tight["agents"].values())
    assert hits > 0
    # The story tells each stop at its step, and the outcome counts them with the ways out.
    text = runner.invoke(app, ["simulate", mission, "--budget", "1"]).output.splitlines()
    assert sum("stopped at its budget" in line for line in text) == hits
    count = f"{hits} reasoning calls stopped at their budget of 1 conflict, told at their steps:"
    at = text.index(count)
    assert text[at - 1].startswith("mission ")
    ways = "  a larger --budget lets them finish; shared plans (--share-plans) often avoid them"
    assert text[at + 1] == ways
    # A run that stops nothing says nothing about the budget.
    assert "budget" not in runner.invoke(app, ["simulate", mission]).output
    blind = runner.invoke(app, ["simulate", mission, "--no-replan", "--format", "json"])
    assert json.loads(blind.output)["budget"] is None


def test_one_call_stopped_by_its_budget_is_told_in_the_singular():
    mission = str(MISSIONS / "blocked_corridor.mission")
    r = runner.invoke(app, ["simulate", mission, "--budget", "2"])
    assert "1 reasoning call stopped at its budget of 2 conflicts, told at its step:" in r.output
