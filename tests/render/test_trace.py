"""Reading traces (docs/trace-format.md) and plan documents: normalised data or located errors."""

from __future__ import annotations

import pytest

from tests.render.conftest import paper_mission, paper_plan, paper_trace_lines, small_mission
from tests.render.tracebuilder import trace_text
from uavdsl.diagnostics import MissionError
from uavdsl.render.inputs import InputError, plan_problems, read_trace
from uavdsl.render.snapshot import snapshot_from_trace
from uavdsl.render.trace import parse_trace, trace_problems


def diagnostic(exc: pytest.ExceptionInfo[MissionError]) -> tuple[str, int, str]:
    (d,) = exc.value.diagnostics
    return d.code, d.span.line, d.message


def test_a_documented_trace_parses_into_header_steps_and_summary():
    trace = parse_trace(trace_text(paper_trace_lines()), "run.jsonl")
    assert trace.header["mission"] == "relay_failure"
    assert [s["step"] for s in trace.steps] == list(range(11))
    assert trace.lines == tuple(range(2, 13))
    assert trace.summary is not None and "targets" in trace.summary
    assert trace.step(6)["events"] == [{"kind": "fail", "subjects": ["r5", "r6", "r7"]}]


def test_optional_keys_get_their_defaults():
    lines = paper_trace_lines(summary=False)
    for key in ("blocked", "contact", "agents", "events", "received", "holders"):
        del lines[1][key]
    del lines[1]["uavs"]["u1"]["status"]
    trace = parse_trace(trace_text(lines), "run.jsonl")
    first = trace.step(0)
    assert first["agents"] == {} and first["events"] == [] and first["holders"] == {}
    assert first["uavs"]["u1"]["status"] == "active"
    assert trace.summary is None  # an interrupted simulation can still be replayed


def test_the_example_lines_of_the_format_document_parse():
    header = {
        "format": "uavdsl-trace/1", "mission": "relay_failure", "strategy": "aware",
        "seed": 0, "horizon": 40, "radio_range": 7, "move_range": 3, "sensing_range": 3,
        "base": {"name": "hb", "at": [0, 0]}, "relays": [{"name": "r1", "at": [0, 6]}],
        "targets": [{"name": "t1", "at": [12, 21]}], "locations": [[0, 0], [0, 3]],
        "uavs": [{"name": "u1", "start": [0, 0]}], "plan": {"u1": [[0, 0], [0, 3]]},
    }  # fmt: skip
    step = {
        "step": 0,
        "uavs": {"u1": {"at": [9, 12], "status": "active", "radio": True, "pictures": ["t1"]}},
        "down": ["r5"], "blocked": [[[3, 3], [3, 6]]], "links": [["hb", "r1"]],
        "contact": [["hb", "r1"], ["u1"]], "holders": {"u1": ["t1"]}, "base_pictures": [],
        "received": {}, "events": [{"kind": "fail", "subjects": ["r5"]}],
        "agents": {"u1": {"unexpected": ["obs(in_contact(u1,hb),false,0)"],
                          "explanation": ["break(r5)"], "replanned": True,
                          "plan": [[9, 9], [6, 9]], "note": "base not in contact"}},
    }  # fmt: skip
    summary = {"summary": {"success": False, "length": None, "staleness": None, "targets": {}}}
    trace = parse_trace(trace_text([header, step, summary]), "doc.jsonl")
    assert trace.step(0)["agents"]["u1"]["plan"] == [[9, 9], [6, 9]]
    assert snapshot_from_trace(trace, 0).down == {"r5"}


@pytest.mark.parametrize(
    ("mutate", "line", "words"),
    [
        (lambda ls: ls[0].update(format="uavdsl-trace/9"), 1, "'format' must be"),
        (lambda ls: ls[0].pop("base"), 1, "missing key 'base'"),
        (lambda ls: ls[3].update(step=7), 4, "expected step 2 here"),
        (lambda ls: ls[2]["uavs"]["u1"].update(at=[1, "x"]), 3, "a location is [x, y]"),
        (lambda ls: ls[2]["uavs"]["u1"].update(status="asleep"), 3, "status must be one of"),
        (lambda ls: ls[2].update(links=[["hb"]]), 3, "a pair is [name, name]"),
        (lambda ls: ls.append({"step": 99}), 14, "nothing may follow the summary"),
        (lambda ls: ls[2].update(agents={"u1": {"heard": [{"uav": "u2"}]}}), 3, "u1 heard"),
    ],
)
def test_a_malformed_line_is_reported_at_its_line(mutate, line, words):
    lines = paper_trace_lines()
    mutate(lines)
    with pytest.raises(MissionError) as exc:
        parse_trace(trace_text(lines), "run.jsonl")
    code, at, message = diagnostic(exc)
    assert (code, at) == ("E903", line) and words in message


def test_a_line_that_is_not_json_is_reported_with_its_column():
    text = trace_text(paper_trace_lines()).replace('"step": 3,', '"step": 3,,', 1)
    with pytest.raises(MissionError) as exc:
        parse_trace(text, "run.jsonl")
    (d,) = exc.value.diagnostics
    assert (d.code, d.span.line) == ("E903", 5) and d.span.column > 1


def test_an_empty_trace_is_an_error():
    with pytest.raises(MissionError) as exc:
        parse_trace("\n", "run.jsonl")
    assert diagnostic(exc)[0] == "E903"


def test_a_trace_of_another_mission_does_not_match():
    trace = parse_trace(trace_text(paper_trace_lines()), "run.jsonl")
    (d,) = trace_problems(trace, small_mission())
    assert d.code == "E904" and "'relay_failure', not 'small'" in d.message
    assert trace_problems(trace, paper_mission()) == []


def test_a_trace_naming_unknown_objects_does_not_match():
    lines = paper_trace_lines()
    lines[3]["down"] = ["r9"]
    lines[4]["uavs"].pop("u2")
    trace = parse_trace(trace_text(lines), "run.jsonl")
    problems = trace_problems(trace, paper_mission())
    assert [(d.code, d.span.line) for d in problems] == [("E904", 4), ("E904", 5)]
    assert "r9" in problems[0].message and "does not place u2" in problems[1].message


def test_read_trace_keeps_the_text_for_quoting(tmp_path):
    path = tmp_path / "run.jsonl"
    path.write_bytes(b'{"format": "uavdsl-trace/1"}\n\xff\n')
    with pytest.raises(InputError) as exc:
        read_trace(path)
    (d,) = exc.value.diagnostics
    assert d.code == "E903" and d.message == "not UTF-8 text" and d.span.line == 2


def test_a_plan_for_another_mission_does_not_match():
    (d,) = plan_problems(paper_plan(), small_mission(), "p.json")
    assert d.code == "E902"
    assert plan_problems(paper_plan(), paper_mission(), "p.json") == []
