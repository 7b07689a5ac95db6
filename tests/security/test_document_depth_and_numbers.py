"""Issue 14, defect 7: plan and trace documents that crashed the reader.

JSON or YAML nested 100 000 or 3 000 deep was a ``RecursionError`` traceback;
an integer of more than 4300 digits, ``"step": 1e999`` or coordinates of
10^30 or 10^400 were ``ValueError``/``OverflowError`` tracebacks in clingo or
in a float conversion. Every one is now a located ``E901`` (plans) or
``E903`` (traces) from the one schema-checking reader, in every command.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.security.conftest import run
from tests.security.documents import plan_document, plan_readers, trace_lines, trace_readers
from uavdsl import limits


def _deep_json(depth: int) -> str:
    return "[" * depth + "]" * depth


def _deep_yaml_block(depth: int) -> str:
    return "".join(f"{'  ' * i}k:\n" for i in range(depth)) + "  " * depth + "v\n"


def _plan_texts(doc: dict) -> dict[str, str]:
    """Plan documents that broke the reader, by what is wrong with them."""

    def mangled(change) -> str:
        copy = json.loads(json.dumps(doc))
        change(copy)
        return json.dumps(copy)

    move = {"step": 0, "action": "move", "to": [3, 0]}
    return {
        "json 100k deep": _deep_json(100_000),
        "json 3000 deep inside the plan": json.dumps(doc)[:-1]
        + ', "extra": {"x": '
        + _deep_json(3000)
        + "}}",
        "yaml flow 3000 deep": "format: uavdsl-plan/1\nextra: " + _deep_json(3000) + "\n",
        "yaml block mappings 1000 deep": _deep_yaml_block(1000),
        "yaml block sequences 3000 deep": "- " * 3000 + "x\n",
        "integer of 5000 digits": json.dumps(doc)[:-1] + ', "steps": ' + "9" * 5000 + "}",
        "step 1e999": mangled(lambda d: d["uavs"]["u1"]["actions"][0].update(step=1e999)).replace(
            "Infinity", "1e999"
        ),
        "coordinates 10^30": mangled(lambda d: d["uavs"]["u1"].update(start=[10**30, 0])),
        "coordinates 10^400": mangled(lambda d: d["uavs"]["u1"].update(start=[10**400, 0])),
        "move to 10^30": mangled(
            lambda d: d["uavs"]["u1"].update(actions=[move | {"to": [0, 10**30]}])
        ),
        "NaN taken": mangled(lambda d: d["metrics"]["targets"]["t1"].update(taken=float("nan"))),
        "yaml alias bomb": "a: &a [x, x, x, x, x, x, x, x, x]\n"
        + "".join(
            f"{c}: &{c} [*{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}, *{p}]\n"
            for p, c in zip("abcdefgh", "bcdefghi", strict=True)
        )
        + "format: uavdsl-plan/1\nuavs: *i\n",
    }


def test_a_plan_needs_far_less_depth_than_the_limit(mission: Path) -> None:
    def depth(value) -> int:
        if isinstance(value, dict | list):
            items = value.values() if isinstance(value, dict) else value
            return 1 + max((depth(v) for v in items), default=0)
        return 0

    assert depth(plan_document(mission)) * 4 <= limits.MAX_DOCUMENT_DEPTH


def test_deep_huge_and_out_of_range_plans_are_located_e901(mission: Path, tmp_path: Path) -> None:
    for what, text in _plan_texts(plan_document(mission)).items():
        path = tmp_path / "plan.json"
        path.write_text(text, encoding="utf-8")
        for args in plan_readers(mission, path, tmp_path):
            result = run(*args, codes=(2,))
            assert f"{path}:" in result.stderr and " E901 " in result.stderr, (what, result.stderr)
            assert len(result.stderr) < 4000, (what, result.stderr[:400])


def test_the_depth_error_points_at_the_bracket_too_deep(tmp_path: Path, mission: Path) -> None:
    path = tmp_path / "plan.json"
    path.write_text('{"a":\n  ' + _deep_json(100), encoding="utf-8")
    result = run("check", mission, path, codes=(2,))
    column = 3 + limits.MAX_DOCUMENT_DEPTH - 1  # the opening brace is level 1
    assert f"{path}:2:{column}: E901 nested more than" in result.stderr, result.stderr


@pytest.mark.parametrize(
    "change",
    [
        lambda s: s | {"extra": _deep_json(3000)},
        lambda s: s | {"step": 1e999},
        lambda s: s | {"received": {"t1": 10**30}},
        lambda s: s | {"uavs": {"u1": {"at": [10**400, 0]}}},
        lambda s: s | {"events": [{"kind": "fail", "subjects": ["hb"], "place": [10**30, 1]}]},
    ],
    ids=["deep", "1e999", "received 10^30", "at 10^400", "event place 10^30"],
)
def test_deep_huge_and_out_of_range_traces_are_located_e903(
    mission: Path, tmp_path: Path, change
) -> None:
    lines = trace_lines(mission, tmp_path)
    step = json.loads(lines[1])
    lines[1] = json.dumps(change(step)).replace("Infinity", "1e999")
    if "extra" in lines[1]:
        lines[1] = lines[1].replace('"' + _deep_json(3000) + '"', _deep_json(3000))
    path = tmp_path / "bad.jsonl"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    for args in trace_readers(mission, path, tmp_path):
        result = run(*args, codes=(2,))
        assert f"{path}:2:" in result.stderr and " E903 " in result.stderr, result.stderr


def test_a_trace_line_of_5000_digits_is_located_e903(mission: Path, tmp_path: Path) -> None:
    lines = trace_lines(mission, tmp_path)
    lines[1] = lines[1].replace('"step": 0', '"step": ' + "1" * 5000, 1)
    assert "1" * 5000 in lines[1]
    path = tmp_path / "bad.jsonl"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    result = run("render", mission, "--trace", path, "-o", tmp_path / "r.html", codes=(2,))
    assert f"{path}:2:" in result.stderr and " E903 " in result.stderr, result.stderr
