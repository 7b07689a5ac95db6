"""The plan document of uavdsl/plan.py: what the planner writes, the checker and simulator read."""

from __future__ import annotations

import json

import pytest
import yaml

from uavdsl.diagnostics import MissionError
from uavdsl.plan import (
    BAD_PLAN,
    PLAN_FORMAT,
    Metrics,
    Plan,
    PlanFormatError,
    TargetMetrics,
    read_plan,
)


def sample_plan() -> Plan:
    return Plan(
        mission="m",
        strategy="aware",
        optimal=True,
        paths={"u1": ((0, 0), (0, 3), (0, 3)), "u2": ((0, 0), (3, 0), (6, 0))},
        metrics=Metrics({"t1": TargetMetrics(1, 2), "t2": TargetMetrics(2, 2)}, length=2),
    )


def test_a_plan_survives_a_round_trip_through_json() -> None:
    plan = sample_plan()
    again = Plan.from_dict(json.loads(json.dumps(plan.to_dict())))
    assert again == plan


def test_actions_are_moves_and_stays_numbered_by_step() -> None:
    doc = sample_plan().to_dict()
    assert doc["format"] == PLAN_FORMAT
    assert doc["uavs"]["u1"] == {
        "start": [0, 0],
        "actions": [{"step": 0, "action": "move", "to": [0, 3]}, {"step": 1, "action": "stay"}],
    }
    assert doc["steps"] == 2


def test_metrics_follow_their_definitions() -> None:
    metrics = sample_plan().metrics
    assert metrics.success
    assert metrics.staleness == 1  # (2 - 1) + (2 - 2)
    assert metrics.to_dict()["targets"]["t1"] == {"taken": 1, "received": 2, "staleness": 1}


def test_a_failed_mission_has_no_length_and_no_total_staleness() -> None:
    metrics = Metrics({"t1": TargetMetrics(3, None)}, length=None)
    assert not metrics.success
    assert metrics.staleness is None
    assert metrics.targets["t1"].staleness is None


def test_after_its_last_step_a_uav_stays_where_it_is() -> None:
    plan = sample_plan()
    assert plan.location("u2", 10) == (6, 0)


@pytest.mark.parametrize(
    ("mutate", "reason"),
    [
        (lambda d: d.pop("uavs"), "missing field 'uavs'"),
        (lambda d: d.update(format="other/1"), "'format' must be"),
        (lambda d: d["uavs"]["u1"]["actions"][1].update(step=5), "action 1 has step 5"),
        (lambda d: d["uavs"]["u1"]["actions"][0].update(action="fly"), "unknown action 'fly'"),
        (lambda d: d["uavs"]["u1"].update(start=[True, 0]), "with integers"),
        (lambda d: d["uavs"]["u1"].update(start=[0]), "a location is [x, y]"),
        (lambda d: d["metrics"].update(length="soon"), "bad metrics"),
    ],
)
def test_a_malformed_document_is_refused_with_a_reason(mutate, reason: str) -> None:
    doc = sample_plan().to_dict()
    mutate(doc)
    with pytest.raises(PlanFormatError, match=reason.replace("[", r"\[").replace("]", r"\]")):
        Plan.from_dict(doc)


def test_a_document_that_is_not_a_mapping_is_refused() -> None:
    with pytest.raises(PlanFormatError, match="mapping"):
        Plan.from_dict([1, 2, 3])


def test_read_plan_reads_json_and_yaml_alike(tmp_path) -> None:
    plan = sample_plan()
    (tmp_path / "p.json").write_text(json.dumps(plan.to_dict()))
    (tmp_path / "p.yaml").write_text(yaml.safe_dump(plan.to_dict()))
    assert read_plan(tmp_path / "p.json") == read_plan(tmp_path / "p.yaml") == plan


@pytest.mark.parametrize(
    ("content", "where", "message"),
    [
        ('{"format": "uavdsl-plan/1",\n  "uavs": }', (2, 11), "not valid JSON"),
        ("format: uavdsl-plan/1\nuavs: [\n", (3, 1), "not valid YAML"),
        (b"format: x\n\xff\n", (2, 1), "not UTF-8"),
        ('{"format": "uavdsl-plan/1"}', (1, 1), "missing field 'uavs'"),
    ],
)
def test_read_plan_locates_what_is_wrong_in_the_file(tmp_path, content, where, message) -> None:
    path = tmp_path / "bad.plan"
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    with pytest.raises(MissionError) as caught:
        read_plan(path)
    (d,) = caught.value.diagnostics
    assert d.code == BAD_PLAN
    assert (d.span.line, d.span.column) == where
    assert message in d.message


def test_read_plan_refuses_a_missing_file_and_an_oversized_one(tmp_path, monkeypatch) -> None:
    with pytest.raises(MissionError, match="cannot read"):
        read_plan(tmp_path / "absent.json")
    monkeypatch.setattr("uavdsl.limits.MAX_PLAN_BYTES", 10)
    (tmp_path / "big.json").write_text(json.dumps(sample_plan().to_dict()))
    with pytest.raises(MissionError, match="too large"):
        read_plan(tmp_path / "big.json")
