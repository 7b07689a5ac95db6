"""Issue 14, defect 4: names spelled like ASP constants that the program defines.

``instance.lp`` says ``#const imax=N.`` for clingo's incremental mode (and
``imin`` for staleness-first missions); a target named ``imax`` used to become
the number N in every fact, so ``plan`` crashed with a ``TermError`` traceback
and the agents explained surprises by ``break(13)``. Such names now become ASP
strings, and the compiled program means the same to plain clingo.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from tests.security.conftest import run
from uavdsl.compile.terms import RESERVED_CONSTANTS, name_term, symbol_name

MISSION = """\
mission m
radio range 7
move range 3
horizon 8
optimize staleness, length
base hb at (0, 0)
relay imax at (0, 6)
target imin at (3, 0)
uav istop at hb
at step 0: fail imax
"""
"""A relay that is down from the start: the agent explains it at once, before it
delivers (at the step it sees the base with every picture it explains nothing)."""


@pytest.mark.parametrize("name", sorted(RESERVED_CONSTANTS))
def test_a_reserved_constant_name_is_a_string_term(name: str) -> None:
    assert str(name_term(name)) == f'"{name}"'
    assert symbol_name(name_term(name)) == name


def test_every_const_the_compiler_emits_is_reserved(tmp_path: Path) -> None:
    path = tmp_path / "m.mission"
    path.write_text(MISSION, encoding="utf-8")
    facts = run("compile", path, codes=(0,)).stdout
    assert set(re.findall(r"#const\s+(\w+)", facts)) <= RESERVED_CONSTANTS
    assert 'target("imin").' in facts and 'uav("istop").' in facts
    assert 'relay("imax").' in facts


def test_plan_and_simulate_keep_the_names(tmp_path: Path) -> None:
    path = tmp_path / "m.mission"
    path.write_text(MISSION, encoding="utf-8")
    plan = run("plan", path, "--format", "json", codes=(0,))
    assert '"istop"' in plan.stdout and '"imin"' in plan.stdout
    simulated = run("simulate", path, codes=(0, 1))
    assert "explains it by break(imax)" in simulated.stdout, simulated.stdout


def test_compiled_program_means_the_same_under_plain_clingo(tmp_path: Path) -> None:
    path = tmp_path / "m.mission"
    path.write_text(MISSION, encoding="utf-8")
    out = tmp_path / "asp"
    run("compile", path, "-o", out, codes=(0,))
    modules = sorted(p.name for p in out.glob("*.lp") if p.name != "instance.lp")
    done = subprocess.run(
        ["clingo", "instance.lp", *modules, "--outf=0", "-V0", "--quiet=1"],
        cwd=out,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert "OPTIMUM FOUND" in done.stdout or "SATISFIABLE" in done.stdout, done.stdout
    answer = done.stdout
    assert 'h(at("istop",' in answer, answer[:2000]
    assert re.search(r"at\(\d+,", answer) is None
