"""The parse cache gives exactly what a full parse gives, spans included, after any edit."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uavdsl.diagnostics import MissionError
from uavdsl.grammar.parser import parse
from uavdsl.lsp.incremental import ParseCache, shift

SETTINGS = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
PATH = "edit.mission"

LINES = st.sampled_from(
    [
        "mission m",
        '"a description"',
        "radio range 7",
        "move range 3",
        "base hb at (0, 0)",
        "relay r1 at (3, 0)",
        "relay r2 at r1",
        "target t1 at (6,",
        "   6)",
        "uav u1 at hb",
        "optimize length,",
        "  staleness",
        "at step 3: fail r1, r2",
        "at step 4: block (0, 0) -- (3, 0)",
        "waypoints from (0, 0) to (9, 9) step 3",
        "# a comment",
        "",
        "   ",
        "link r1 -- (6, 6)  # note",
        "uav",
        "(",
        ")",
        ",",
        '"',
    ]
)
TEXTS = st.lists(LINES, min_size=0, max_size=12).map("\n".join)
VALID = st.sampled_from(
    [
        "mission m",
        'mission m\n"a description"',
        'mission m "on one line"',
        "radio range 7",
        "base hb at (0, 0)",
        "relay r1 at (3, 0)",
        "relay r2 at r1  # note",
        "target t1 at (6,\n   6)",
        "optimize length,\n  staleness",
        "at step 3: fail r1, r2",
        "at step 4: block (0, 0) -- (3, 0)",
        "waypoints from (0, 0) to (9, 9) step 3",
        "# a comment",
        "",
    ]
)


@st.composite
def edits(draw: st.DrawFn) -> tuple[str, str]:
    """A text (mostly one that parses) and the same text after one edit an editor could send."""
    units = draw(st.lists(st.one_of(VALID, VALID, VALID, LINES), min_size=1, max_size=12))
    lines = "\n".join(units).split("\n")
    edited = list(lines)
    where = draw(st.integers(0, len(lines) - 1))
    kind = draw(st.sampled_from(["replace", "insert", "delete", "type", "join"]))
    if kind == "replace":
        edited[where] = draw(LINES)
    elif kind == "insert":
        edited[where:where] = draw(st.lists(LINES, min_size=1, max_size=3))
    elif kind == "delete":
        del edited[where : where + draw(st.integers(1, 3))]
    elif kind == "type":
        line = edited[where]
        at = draw(st.integers(0, len(line)))
        edited[where] = line[:at] + draw(st.sampled_from(list('x1 ,()"#:-'))) + line[at:]
    elif where + 1 < len(edited):
        edited[where : where + 2] = [edited[where] + edited[where + 1]]
    return "\n".join(lines), "\n".join(edited)


def outcome(parser, text: str):
    try:
        return parser(text, PATH).statements
    except MissionError as error:
        return error.diagnostics


@SETTINGS
@given(edits())
def test_after_an_edit_the_cache_parses_what_a_full_parse_does(pair: tuple[str, str]) -> None:
    before, after = pair
    cache = ParseCache()
    assert outcome(cache.parse, before) == outcome(parse, before)
    assert outcome(cache.parse, after) == outcome(parse, after)


@SETTINGS
@given(st.lists(TEXTS, min_size=2, max_size=5))
def test_a_sequence_of_texts_parses_like_each_text_alone(texts: list[str]) -> None:
    cache = ParseCache()
    for text in texts:
        assert outcome(cache.parse, text) == outcome(parse, text)


def test_an_edit_on_one_line_of_a_large_file_reparses_only_around_it() -> None:
    lines = ["mission big", "radio range 7", "move range 3", "base hb at (0, 0)"]
    lines += [f"waypoint w{i} at ({i}, 0)" for i in range(2000)] + ["uav u1 at hb"]
    cache = ParseCache()
    cache.parse("\n".join(lines), PATH)
    lines[1000] = "waypoint w996 at (996,  1)"
    assert (
        cache.parse("\n".join(lines), PATH).statements == parse("\n".join(lines), PATH).statements
    )
    assert cache.reparsed <= 3
    lines.insert(10, "relay r at (1, 1)")
    assert (
        cache.parse("\n".join(lines), PATH).statements == parse("\n".join(lines), PATH).statements
    )
    assert cache.reparsed <= 4


def test_an_edit_that_opens_a_parenthesis_reparses_everything() -> None:
    text = "mission m\nbase hb at (0, 0)\nuav u1 at hb\nhorizon 5\n"
    cache = ParseCache()
    cache.parse(text, PATH)
    broken = text.replace("hb at (0, 0)", "hb at (0,")
    assert outcome(cache.parse, broken) == outcome(parse, broken)
    assert cache.statements is None  # nothing cached from a text that does not parse


def test_shift_moves_every_span_and_nothing_else() -> None:
    (statement,) = parse("\nlink (1, 2) -- r1\n", PATH).statements
    moved = shift(statement, 3)
    assert moved.span.line == statement.span.line + 3 == 5
    assert moved.a.x.span.line == 5 and moved.b.span.end_line == 5
    assert shift(moved, -3) == statement
