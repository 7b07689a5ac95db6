"""Issue 14, defect 3: outputs that overwrote inputs, unknown extensions, half-written files.

``plan m.mission -o m.mission`` and ``simulate m.mission --trace m.mission``
exited 0 and replaced the mission; ``-o`` onto an included fragment did the
same; ``-o x.txt`` wrote JSON. Every command that writes now goes through
:func:`uavdsl.cli.common.write_output`: a located ``E907`` for an unknown
extension or for any file the command reads (followed through symbolic and
hard links), and an atomic write (temporary file, then rename).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tests.security.conftest import SMALL, run
from tests.security.documents import plan_document
from uavdsl.cli import common


@pytest.fixture
def project(tmp_path: Path) -> Path:
    """A mission that includes a fragment, with a plan and a trace of it."""
    (tmp_path / "ranges.mission").write_text("radio range 7\nmove range 3\n", encoding="utf-8")
    text = SMALL.replace("radio range 7\nmove range 3\n", 'include "ranges.mission"\n')
    (tmp_path / "m.mission").write_text(text, encoding="utf-8")
    return tmp_path


def _unchanged(project: Path) -> None:
    assert (project / "ranges.mission").read_text() == "radio range 7\nmove range 3\n"
    assert (project / "m.mission").read_text().startswith("mission m\n")


@pytest.mark.parametrize("target", ["m.mission", "ranges.mission"])
def test_no_command_writes_over_the_mission_or_an_include(project: Path, target: str) -> None:
    m, out = project / "m.mission", project / target
    for args in (
        ["plan", m, "-o", out],
        ["simulate", m, "--trace", out],
        ["render", m, "-o", out],
    ):
        result = run(*args, codes=(2,))
        assert f"{out}:1:1: E907 " in result.stderr, result.stderr
        _unchanged(project)


def test_an_input_reached_through_a_link_is_refused_too(project: Path) -> None:
    m = project / "m.mission"
    (project / "via-symlink.json").symlink_to(project / "ranges.mission")
    os.link(project / "m.mission", project / "via-hardlink.jsonl")
    result = run("plan", m, "-o", project / "via-symlink.json", codes=(2,))
    assert "ranges.mission, an input of this command" in result.stderr
    result = run("simulate", m, "--trace", project / "via-hardlink.jsonl", codes=(2,))
    assert "E907 refusing to overwrite" in result.stderr, result.stderr
    _unchanged(project)


def test_a_plan_or_trace_being_read_is_not_overwritten(project: Path) -> None:
    m = project / "m.mission"
    plan = project / "plan.json"
    run("plan", m, "-o", plan, codes=(0,))
    before = plan.read_bytes()
    trace = project / "run.jsonl"
    run("simulate", m, "--trace", trace, codes=(0,))
    result = run("render", m, "--trace", trace, "-o", project / "x.html", codes=(0,))
    os.link(plan, project / "plan.svg")
    result = run("render", m, "--plan", plan, "-o", project / "plan.svg", codes=(2,))
    assert "E907 refusing to overwrite" in result.stderr
    assert plan.read_bytes() == before


def test_the_mission_named_like_an_output_is_still_protected(tmp_path: Path) -> None:
    root = tmp_path / "m.json"
    root.write_text(SMALL, encoding="utf-8")
    result = run("plan", root, "-o", root, codes=(2,))
    assert f"{root}:1:1: E907 refusing to overwrite" in result.stderr
    assert root.read_text() == SMALL


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["plan", "{m}", "-o", "{d}/x.txt"], "write .json, .yaml or .yml"),
        (["simulate", "{m}", "--trace", "{d}/run.txt"], "write .jsonl or .ndjson"),
        (["render", "{m}", "-o", "{d}/map.pdf"], "write .svg, .png or .html"),
    ],
)
def test_unknown_extensions_are_refused_before_any_work(
    project: Path, args: list[str], message: str
) -> None:
    filled = [a.format(m=project / "m.mission", d=project) for a in args]
    result = run(*filled, codes=(2,))
    assert " E907 " in result.stderr and message in result.stderr, result.stderr
    assert not any(p.suffix in (".txt", ".pdf") for p in project.iterdir())


def test_the_plan_document_still_follows_the_extension(project: Path) -> None:
    out = project / "plan.yaml"
    run("plan", project / "m.mission", "--format", "json", "-o", out, codes=(0,))
    assert out.read_text().startswith("format: uavdsl-plan/1")
    assert plan_document(project / "m.mission")["format"] == "uavdsl-plan/1"


def test_compile_does_not_write_over_its_own_modules(tmp_path: Path) -> None:
    from uavdsl.cli.common import load_mission
    from uavdsl.compile import compile_mission

    m = tmp_path / "m.mission"
    m.write_text(SMALL, encoding="utf-8")
    asp = compile_mission(load_mission(m), "aware").modules[0].parent
    result = run("compile", m, "-o", asp, codes=(2,))
    assert "E907 refusing to overwrite" in result.stderr


def test_an_interrupted_write_leaves_the_old_file_whole(tmp_path: Path, monkeypatch) -> None:
    out = tmp_path / "plan.json"
    out.write_text("old", encoding="utf-8")

    def interrupted(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(common.os, "replace", interrupted)
    with pytest.raises(common.CannotRun, match="E907 cannot write: no space left on device"):
        common.write_output(out, "new" * 1000)
    assert out.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.json"]


def test_a_new_output_gets_the_usual_permissions(tmp_path: Path) -> None:
    out = tmp_path / "plan.json"
    common.write_output(out, "{}")
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask
    assert out.read_text() == "{}"
