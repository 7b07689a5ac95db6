"""The network in simulate's outputs: text, JSON, YAML, trace, replay; --network and --seed."""

from __future__ import annotations

import json
from pathlib import Path

import yaml
from typer.testing import CliRunner

from tests.render.test_browser import browser, load  # noqa: F401  (a fixture and a helper)
from uavdsl.checks.files import load_checked
from uavdsl.cli import app
from uavdsl.render.replay import render_replay
from uavdsl.render.trace import parse_trace

MISSIONS = Path(__file__).resolve().parents[2] / "missions"
LOSSY = str(MISSIONS / "net_lossy_link.mission")
TRAFFIC = str(MISSIONS / "net_traffic_fifo.mission")
runner = CliRunner()

COUNTERS = {"offered", "sent", "lost", "delivered", "dropped"}


def _simulate(*args: str):
    return runner.invoke(app, ["simulate", *args])


def test_the_json_report_has_the_network_counters() -> None:
    done = _simulate(TRAFFIC, "--no-replan", "--format", "json")
    assert done.exit_code == 0, done.output
    net = json.loads(done.stdout)["network"]
    assert net["model"] == "unreliable"
    assert set(net["pictures"]) == set(net["background"]) == COUNTERS
    assert net["background"]["offered"] > 0 and net["max_queue"]["messages"] > 0
    assert net["settings"]["priority"] == "fifo"


def test_the_yaml_report_has_the_same_counters_as_the_json_one() -> None:
    as_json = json.loads(_simulate(TRAFFIC, "--no-replan", "--format", "json").stdout)
    as_yaml = yaml.safe_load(_simulate(TRAFFIC, "--no-replan", "--format", "yaml").stdout)
    assert as_yaml["network"] == as_json["network"]


def test_the_text_report_tells_what_the_network_did() -> None:
    text = _simulate(TRAFFIC, "--no-replan").stdout
    assert "network (unreliable): bandwidth 2" in text
    assert "background messages: offered" in text
    assert "largest queue:" in text and "at r2" in text


def test_network_ideal_overrides_the_file() -> None:
    done = _simulate(LOSSY, "--no-replan", "--network", "ideal", "--format", "json")
    report = json.loads(done.stdout)
    assert "network" not in report
    assert report["metrics"]["length"] == 8  # the plan's, on the ideal network


def test_network_unreliable_on_a_mission_without_statements_changes_nothing() -> None:
    plain = str(MISSIONS / "bridge.mission")
    ideal = json.loads(_simulate(plain, "--no-replan", "--format", "json").stdout)
    other = json.loads(
        _simulate(plain, "--no-replan", "--network", "unreliable", "--format", "json").stdout
    )
    assert other["network"]["pictures"]["lost"] == 0
    assert other["metrics"] == ideal["metrics"]


def test_an_unknown_network_is_refused() -> None:
    done = _simulate(LOSSY, "--network", "perfect")
    assert done.exit_code == 2


def test_the_same_mission_and_seed_give_the_same_bytes_and_seeds_differ() -> None:
    runs = [
        _simulate(LOSSY, "--no-replan", "--seed", s, "--format", "json").stdout
        for s in ("0", "0", "1")
    ]
    assert runs[0] == runs[1]
    assert runs[0] != runs[2]


def test_the_trace_records_loads_and_queues(tmp_path: Path) -> None:
    trace = tmp_path / "run.jsonl"
    done = _simulate(TRAFFIC, "--no-replan", "--trace", str(trace))
    assert done.exit_code == 0
    parsed = parse_trace(trace.read_text(encoding="utf-8"), str(trace))
    assert parsed.header["network"]["bandwidth"] == 2
    loads = [load for step in parsed.steps for load in step["network"]["loads"]]
    assert any(x[:2] == ["r2", "r1"] and x[2] > 0 for x in loads)
    assert max(max(s["network"]["queues"].values(), default=0) for s in parsed.steps) > 0
    assert parsed.summary["network"]["max_queue"]["node"] == "r2"


def test_the_replay_shows_link_load_losses_and_queues(browser, tmp_path: Path) -> None:  # noqa: F811
    trace_file = tmp_path / "run.jsonl"
    _simulate(LOSSY, "--no-replan", "--trace", str(trace_file))
    trace = parse_trace(trace_file.read_text(encoding="utf-8"), str(trace_file))
    lost_at = next(s["step"] for s in trace.steps if s["network"]["pictures"]["lost"])
    page = tmp_path / "replay.html"
    page.write_text(render_replay(load_checked(LOSSY), trace), encoding="utf-8")
    dom = load(browser, page, f"step={lost_at}", tmp_path)
    (_, link, _) = dom.one(data_link="hb u1")
    assert "lossy" in link["class"] and int(link["data-lost"]) >= 1
    assert float(link["stroke-width"]) > 1.6
    (_, queue, text) = dom.one(**{"class": "queue", "data_node": "u1"})
    assert text == f"q {queue['data-queue']}"
    (_, _, queues) = dom.one(id="network-queues")
    assert "u1" in queues
