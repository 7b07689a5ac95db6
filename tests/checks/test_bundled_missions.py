"""The missions shipped in missions/: valid, lint-clean, and together using every statement."""

from __future__ import annotations

from pathlib import Path

import pytest

from uavdsl.checks.files import analyze
from uavdsl.grammar import ast
from uavdsl.grammar.loader import load

MISSIONS = Path(__file__).resolve().parents[2] / "missions"
ROOTS = sorted(p for p in MISSIONS.glob("*.mission"))


def test_there_are_bundled_missions() -> None:
    assert len(ROOTS) >= 5
    assert (MISSIONS / "relay_failure.mission") in ROOTS


@pytest.mark.parametrize("path", ROOTS, ids=lambda p: p.stem)
def test_a_bundled_mission_validates_and_lints_clean(path: Path) -> None:
    report = analyze([path], lint=True)
    assert report.problems == ()
    assert [f"{d.span.line}:{d.span.column} {d.code} {d.message}" for d in report.diagnostics] == []
    (file,) = report.files
    m = file.mission
    assert m is not None
    assert m.horizon <= 40 and len(m.locations) <= 64 and len(m.uavs) <= 3


@pytest.mark.parametrize("path", ROOTS, ids=lambda p: p.stem)
def test_a_bundled_mission_starts_with_a_header_comment(path: Path) -> None:
    assert path.read_text(encoding="utf-8").startswith(f"# {path.stem}: ")


def test_the_whole_directory_lints_clean_with_fragments_checked_through_includers() -> None:
    report = analyze([MISSIONS], lint=True)
    assert report.diagnostics == () and report.problems == ()
    assert {Path(f.path).name for f in report.files} == {p.name for p in ROOTS}


def _features(statements) -> set[str]:
    found = set()
    for s in statements:
        match s:
            case ast.MissionDecl(description=d) if d:
                found.add("description")
            case ast.RangeDecl(kind=k):
                found.add(f"{k} range")
            case ast.HorizonDecl():
                found.add("horizon")
            case ast.ObjectDecl(kind=k):
                found.add(k)
            case ast.LatticeDecl():
                found.add("waypoints")
            case ast.UavDecl(at=ast.Name()):
                found.add("uav at name")
            case ast.UavDecl(at=ast.Coord()):
                found.add("uav at coordinate")
            case ast.LinkDecl():
                found.add("link")
            case ast.NoflyDecl():
                found.add("nofly")
            case ast.IncludeDecl():
                found.add("include")
            case ast.OptimizeDecl(objectives=objs):
                found.add("optimize " + ", ".join(o.value for o in objs))
            case ast.EventDecl(kind=k):
                found.add(k)
    return found


def test_the_bundled_missions_together_use_every_statement() -> None:
    used = set().union(*(_features(load(p).statements) for p in ROOTS))
    expected = {
        "description",
        "radio range",
        "move range",
        "sensing range",
        "horizon",
        "base",
        "relay",
        "target",
        "waypoint",
        "waypoints",
        "uav at name",
        "uav at coordinate",
        "link",
        "nofly",
        "include",
        "optimize length, staleness",
        "optimize staleness, length",
        *ast.EVENT_KINDS,
    }
    assert expected - used == set()


@pytest.mark.parametrize(
    "stem", ["relay_repair", "uav_abort", "uav_lost", "uav_divert", "blocked_corridor"]
)
def test_there_is_a_small_mission_per_event_kind(stem: str) -> None:
    assert (MISSIONS / f"{stem}.mission").exists()
