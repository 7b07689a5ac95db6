"""Formatting never changes what a mission means: the same checked mission, the same ASP facts.

Inputs: the bundled missions made messy (spacing, blank lines, indentation),
and generated checked missions written with random layout noise.
"""

from __future__ import annotations

import random
import re
import shutil
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.checks.mangle import mangled
from uavdsl.checks.resolve import check
from uavdsl.compile.compiler import compile_mission
from uavdsl.diagnostics import MissionError
from uavdsl.fmt import format_source, format_text, meaning
from uavdsl.grammar.loader import load, load_text

ROOT = Path(__file__).resolve().parents[2]
MISSIONS = ROOT / "missions"
ROOTS = sorted(MISSIONS.glob("*.mission"))
SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def messy(text: str, seed: int) -> str:
    """The same mission with its layout scrambled: random blanks around tokens, more blank lines."""
    rng = random.Random(seed)

    def noise(_: re.Match) -> str:
        return rng.choice(["", " ", "  ", "\t"])

    out = []
    for line in text.split("\n"):
        if line.lstrip().startswith("#") or '"' in line:
            out.append(rng.choice(["", "   "]) + line.strip())
        else:
            line = re.sub(r"(?<=[(,:])|(?=[),:])", noise, line)
            line = re.sub(r" ", lambda _: rng.choice([" ", "  ", "\t "]), line)
            out.append(rng.choice(["", " ", "\t"]) + line + rng.choice(["", "  "]))
        if not line.strip():  # a blank line becomes several
            out.extend(rng.choice(["", "  ", "\t"]) for _ in range(rng.randint(0, 3)))
    return "\n".join(out)


def facts_of(mission) -> dict[str, str]:
    return {s: compile_mission(mission, s).facts for s in ("aware", "optimistic", "unaware")}


def test_bundled_missions_are_canonical() -> None:
    for path in sorted(MISSIONS.rglob("*.mission")):
        text = path.read_text(encoding="utf-8")
        assert format_source(text, str(path)) == text, path


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_messy_bundled_missions_format_back_to_the_same_text_and_facts(
    tmp_path: Path, seed: int
) -> None:
    copy = tmp_path / "missions"
    shutil.copytree(MISSIONS, copy)
    files = sorted(copy.rglob("*.mission"))
    originals = {path: path.read_text(encoding="utf-8") for path in files}
    for path in files:
        scrambled = messy(originals[path], seed)
        assert scrambled != originals[path]
        path.write_text(scrambled, encoding="utf-8")
    scrambled_missions = {root.name: check(load(copy / root.name)).mission for root in ROOTS}
    for path in files:
        path.write_text(format_source(path.read_text(encoding="utf-8"), str(path)), "utf-8")
        assert path.read_text(encoding="utf-8") == originals[path], path
    for root in ROOTS:
        before, after = scrambled_missions[root.name], check(load(copy / root.name)).mission
        assert before is not None and after == before
        assert facts_of(after) == facts_of(before)


NAMES = st.sampled_from(["a", "b1", "relay_x", "t", "long_name_here", "w"])
BLANK = st.sampled_from(["", " ", "  ", "\t", " \t "])


@st.composite
def written_missions(draw: st.DrawFn) -> str:
    """A checked mission (base, relays, targets, UAVs, a lattice, events), laid out at random."""

    def sp() -> str:
        return draw(BLANK)

    def coord(x: int, y: int) -> str:
        return f"({sp()}{x}{sp()},{sp()}{y}{sp()})"

    def gap() -> str:
        return draw(st.sampled_from(["", "", "\n", "\n\n\n", "\n# a comment\n", "\n   \n"]))

    lines = [f"mission{sp()} m" + gap()]
    if draw(st.booleans()):
        lines.append(f'{sp()}"described{sp()}here"')
    lines.append(f"radio range {draw(st.integers(1, 9))}{sp()}")
    lines.append(f"move{sp()} range {draw(st.integers(1, 6))}" + gap())
    lines.append(f"{sp()}base hb at {coord(0, 0)}")
    lines.append(f"waypoints from{sp()} {coord(0, 0)} to {coord(6, 6)} step 3" + gap())
    names = draw(st.lists(NAMES, min_size=2, max_size=5, unique=True))
    relays, targets = names[: len(names) // 2], names[len(names) // 2 :]
    for r in relays:
        x, y = draw(st.sampled_from([0, 3, 6])), draw(st.sampled_from([0, 3, 6]))
        note = draw(st.sampled_from(["", "  # r"]))
        lines.append(f"relay{sp()} {r}{sp()} at {coord(x, y)}{note}")
    for t in targets:
        lines.append(f"target {t} at {coord(draw(st.integers(0, 8)), draw(st.integers(0, 8)))}")
    lines.append(gap() + f"uav u1 at hb\nuav{sp()} u22 at {coord(3, 3)}")
    objectives = draw(st.permutations(["length", "staleness"]))
    between = draw(st.sampled_from([" ", "\n  "]))
    lines.append(f"optimize {objectives[0]}{sp()},{between}{objectives[1]}")
    if draw(st.booleans()):
        lines.append(f"{sp()}share{sp()} plans{sp()}")
    if relays:
        lines.append(f"at step {draw(st.integers(1, 9))}{sp()}:{sp()}fail {relays[0]}")
    lines.append(f"at step 4:divert u1 to{sp()}{coord(6, 6)}")
    lines.append(f"at step 5: block {coord(0, 0)}{sp()}--{sp()}{coord(3, 0)}")
    return "\n".join(lines) + draw(st.sampled_from(["", "\n", "\n\n"]))


@SETTINGS
@given(written_missions())
def test_generated_missions_keep_their_meaning_and_formatting_is_idempotent(text: str) -> None:
    before = check(load_text(text, "g.mission")).mission
    assert before is not None
    formatted = format_source(text, "g.mission")
    assert format_text(formatted) == formatted
    after = check(load_text(formatted, "g.mission")).mission
    assert after == before
    assert facts_of(after) == facts_of(before)


TEXTS = tuple(p.read_text(encoding="utf-8") for p in ROOTS)


@SETTINGS
@given(text=mangled(TEXTS), layout=st.integers(0, 3))
def test_mangled_missions_are_formatted_faithfully_or_left_alone(text: str, layout: int) -> None:
    """Whatever a person typed: a syntax error is reported, anything else keeps its meaning."""
    text = messy(text, layout) if layout else text
    try:
        before = meaning("m.mission", text)
    except MissionError:
        with pytest.raises(MissionError):
            format_source(text, "m.mission")
        return
    formatted = format_source(text, "m.mission")
    assert meaning("m.mission", formatted) == before
    assert format_text(formatted) == formatted
