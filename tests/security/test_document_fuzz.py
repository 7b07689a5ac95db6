"""Issue 14: plan and trace documents from a hostile generator never crash a command.

A Hypothesis strategy takes the planner's own plan document, or a real
simulation trace, and replaces parts of it with values that are deep, huge
or of the wrong type (nesting far beyond ``MAX_DOCUMENT_DEPTH``, integers of
thousands of digits, ``inf`` and ``nan``, booleans and strings where numbers
go, strings with control characters and line separators), then writes it as
JSON or YAML. ``check``, ``simulate --plan`` and ``render --trace`` must end
with a result or a clean diagnostic: exit 0, 1 or 2, never a traceback, and
exit 2 only with a coded ``E9xx`` line.
"""

from __future__ import annotations

import copy
import json
import re
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from tests.security.conftest import SMALL, run
from tests.security.documents import plan_document, trace_lines

CODED = re.compile(r":\d+:\d+: E9\d\d ")

plausible = st.one_of(
    st.integers(0, 8),
    st.sampled_from([[0, 0], [3, 0], [6, 0], "stay", "aware", "unaware", "m", "u1", "t1"]),
)
"""Values of the right type and range, so that some documents read and then run."""

scalars = st.one_of(
    plausible,
    plausible,
    st.none(),
    st.booleans(),
    st.integers(),
    st.sampled_from([10**30, -(10**30), 10**400, 2**63, -1, 0, 1]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(alphabet=st.characters(codec="utf-8", exclude_categories=["Cs"]), max_size=12),
    st.sampled_from(["false", "true", " 1 ", "1.9", "length", "\u2028", "\x1b[2J", "move"]),
)
"""Single values, many of them wrong where they land."""


def _deep(depth: int, kind: str) -> Any:
    value: Any = 0
    for _ in range(depth):
        value = [value] if kind == "list" else {"k": value}
    return value


values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=4)
    ),
    max_leaves=12,
) | st.builds(_deep, st.integers(30, 3000), st.sampled_from(["list", "dict"]))
"""Any JSON-like value, including ones nested far deeper than a document may be."""


@st.composite
def mangled(draw: st.DrawFn, document: Any) -> Any:
    """``document`` with one to three of its parts (or the whole) replaced by a drawn value."""
    doc = copy.deepcopy(document)
    for _ in range(draw(st.integers(1, 3))):
        value = draw(values)
        parent, key = None, None
        node = doc
        while isinstance(node, dict | list) and node and draw(st.integers(0, 4)) > 0:
            keys = list(node) if isinstance(node, dict) else list(range(len(node)))
            parent, key = node, draw(st.sampled_from(keys))
            node = node[key]
        if parent is None:
            doc = value
        else:
            parent[key] = value
    return doc


def _dump(value: Any, as_yaml: bool) -> str:
    if as_yaml:
        try:
            return yaml.safe_dump(value, allow_unicode=True, width=10**9)
        except (RecursionError, yaml.YAMLError):
            pass
    try:
        return json.dumps(value, allow_nan=True, ensure_ascii=False)
    except RecursionError:  # deeper than json can write: write the brackets by hand
        return "[" * 5000 + "]" * 5000


def _clean(result, allowed: tuple[int, ...]) -> None:
    code = CODED.search(result.stderr)
    event(f"exit {result.exit_code}" + (f" {code.group().split()[-1]}" if code else ""))
    assert result.exit_code in allowed
    if result.exit_code == 2:
        assert code, result.stderr[:2000]


@pytest.fixture(scope="module")
def corpus(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    root = tmp_path_factory.mktemp("fuzz")
    mission = root / "m.mission"
    mission.write_text(SMALL, encoding="utf-8")
    return {
        "root": root,
        "mission": mission,
        "plan": plan_document(mission),
        "trace": [json.loads(line) for line in trace_lines(mission, root)],
    }


FUZZ = settings(
    max_examples=20,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)


@FUZZ
@given(data=st.data(), as_yaml=st.booleans())
def test_mangled_plans_never_crash_check_or_simulate(corpus, data, as_yaml: bool) -> None:
    doc = data.draw(mangled(corpus["plan"]))
    path = corpus["root"] / "plan.yaml"
    path.write_text(_dump(doc, as_yaml), encoding="utf-8")
    _clean(run("check", corpus["mission"], path), (0, 1, 2))
    _clean(run("simulate", corpus["mission"], "--plan", path), (0, 1, 2))


@FUZZ
@given(data=st.data())
def test_mangled_traces_never_crash_render(corpus, data) -> None:
    lines = data.draw(mangled(corpus["trace"]))
    if not isinstance(lines, list):
        lines = [lines]
    path = corpus["root"] / "run.jsonl"
    path.write_text("\n".join(_dump(line, False) for line in lines) + "\n", encoding="utf-8")
    out = corpus["root"] / "replay.html"
    _clean(run("render", corpus["mission"], "--trace", path, "-o", out), (0, 2))
