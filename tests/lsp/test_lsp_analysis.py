"""What the server answers, computed without a protocol: the index over the front end's findings."""

from __future__ import annotations

from pathlib import Path

import pytest

from uavdsl import limits
from uavdsl.checks.files import check_file
from uavdsl.diagnostics import Diagnostic, Span
from uavdsl.lsp.analysis import analyse, completions, suggested_fix

ROOT = Path(__file__).resolve().parents[2]
BUNDLED = sorted((ROOT / "missions").glob("*.mission"))


@pytest.mark.parametrize("path", BUNDLED, ids=lambda p: p.name)
def test_the_diagnostics_are_those_of_lint(path: Path, monkeypatch) -> None:
    monkeypatch.chdir(ROOT)
    relative = path.relative_to(ROOT)
    analysis = analyse(str(path), path.read_text())
    lint = check_file(relative, lint=True).diagnostics
    shown = [(d.code, d.message, d.help, d.span.line, d.span.column) for d in lint]
    assert [
        (d.code, d.message, d.help, d.span.line, d.span.column) for d in analysis.diagnostics
    ] == shown


def test_unsaved_text_is_analysed_with_its_includes_read_from_disk(tmp_path: Path) -> None:
    (tmp_path / "part.mission").write_text("radio range 5\nmove range 3\nrelay r1 at (3, 0)\n")
    root = tmp_path / "m.mission"
    root.write_text("this is not what the editor has\n")
    text = 'mission m\ninclude "part.mission"\nbase hb at (0, 0)\ntarget t at r1\nuav u at hb\n'
    analysis = analyse(str(root), text)
    assert analysis.mission is not None and analysis.mission.relays == ("r1",)
    assert analysis.declarations["r1"].span.file.endswith("part.mission")
    uses = analysis.references("r1")
    assert [(Path(o.span.file).name, o.span.line, o.declaration) for o in uses] == [
        ("part.mission", 3, True),
        ("m.mission", 4, False),
    ]
    assert [s.name for s in analysis.symbols(str(root))] == ["m", "hb", "t", "u"]


def test_unsaved_text_follows_the_loaders_include_rules(tmp_path: Path) -> None:
    (tmp_path / "inner").mkdir()
    root = tmp_path / "inner" / "m.mission"
    (tmp_path / "outside.mission").write_text("horizon 3\n")
    text = 'mission m\ninclude "../outside.mission"\ninclude "/etc/hosts.mission"\n'
    codes = [d.code for d in analyse(str(root), text).diagnostics]
    assert codes.count("E022") == 2


def test_unsaved_text_over_the_size_limit_is_refused(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(limits, "MAX_FILE_BYTES", 50)
    analysis = analyse(str(tmp_path / "m.mission"), "mission m\n" + "# padding\n" * 10)
    assert [d.code for d in analysis.diagnostics] == ["E004"]


def test_a_binary_buffer_is_refused_like_a_binary_file(tmp_path: Path) -> None:
    analysis = analyse(str(tmp_path / "m.mission"), "mission\0 m\n")
    assert [d.code for d in analysis.diagnostics] == ["E002"]


def test_a_did_you_mean_in_the_help_or_the_message_is_the_fix() -> None:
    span = Span.point("m.mission")
    assert (
        suggested_fix(Diagnostic("E102", "unknown name `bh`", span, help="did you mean `hb`?"))
        == "hb"
    )
    assert (
        suggested_fix(Diagnostic("E011", "unknown statement `relya`; did you mean `relay`?", span))
        == "relay"
    )
    assert suggested_fix(Diagnostic("E102", "unknown name `zz`", span)) is None


MISSION = (
    "mission m\nradio range 7\nmove range 3\nbase hb at (0, 0)\nrelay r1 at (3, 0)\n"
    "target t1 at (6, 0)\nuav u1 at hb\n"
)


@pytest.fixture(scope="module")
def known(tmp_path_factory: pytest.TempPathFactory):
    return analyse(str(tmp_path_factory.mktemp("c") / "m.mission"), MISSION)


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        ("uav u2 ", ["at"]),
        ("uav u2 at ", ["hb", "r1", "t1"]),
        ("link r1 -- ", ["hb", "r1", "t1"]),
        ("at ", ["step"]),
        ("at step 3: fail ", ["hb", "r1", "u1"]),
        ("at step 3: divert ", ["u1"]),
        ("at step 3: divert u1 ", ["to"]),
        ("at step 3: divert u1 to ", ["hb", "r1", "t1"]),
        ("optimize staleness, ", ["length"]),
        ("move ", ["range"]),
        ("relay ", []),
        ("uav u2 at (", []),
        ('mission m "a ', []),
        ("base hb at (0, 0) # ", []),
        ("horizon horizon ", []),
    ],
)
def test_completion_offers_what_the_grammar_accepts_next(known, line: str, expected) -> None:
    assert [c.label for c in completions([line], 0, len(line), known)] == expected


def test_completion_at_the_start_of_a_line_offers_the_statement_keywords(known) -> None:
    labels = [c.label for c in completions(["ra"], 0, 2, known)]
    assert {"mission", "radio", "relay", "uav", "waypoints", "at", "include"} <= set(labels)
    assert all(c.kind == "keyword" for c in completions(["ra"], 0, 2, known))


def test_completion_continues_a_statement_from_the_line_above(known) -> None:
    lines = ["at step 3: fail r1,", "  "]
    assert [c.label for c in completions(lines, 1, 2, known)] == ["hb", "r1", "u1"]


def test_hover_explains_each_kind(known) -> None:
    assert known.hover("u1").splitlines()[1] == "starts at `hb` = `(0, 0)`  "
    assert "radio neighbours (radio range 7): `hb`" in known.hover("r1")
    assert "reachable by `u1` (2 steps)" in known.hover("t1")
    assert known.hover("nobody") is None
