"""The include loader: reading rules, include resolution and its security rules.

Every test runs in a temporary project directory that is the current
directory, so included files are named by their relative paths.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from uavdsl import limits
from uavdsl.diagnostics import Span
from uavdsl.grammar import ast
from uavdsl.grammar.loader import LoadedMission, load, load_text

VALID = (
    "mission m\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
)


@pytest.fixture
def project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.chdir(tmp_path)
    return tmp_path


def write(root: Path, files: dict[str, str | bytes]) -> None:
    for name, content in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content, encoding="utf-8")


def codes(loaded: LoadedMission) -> list[tuple[str, str]]:
    return [(d.code, f"{d.span.file}:{d.span.line}:{d.span.column}") for d in loaded.diagnostics]


def origins(loaded: LoadedMission) -> list[tuple[str, str, int]]:
    return [(type(s).__name__, s.span.file, s.span.line) for s in loaded.statements]


# -- reading


def test_a_valid_mission_loads_without_diagnostics(project: Path) -> None:
    write(project, {"main.mission": VALID})
    loaded = load("main.mission")
    assert loaded.diagnostics == ()
    assert loaded.ok
    assert loaded.root == "main.mission"
    assert len(loaded.statements) == 6
    assert dict(loaded.sources) == {"main.mission": VALID}
    assert dict(loaded.includes) == {}


def test_the_root_is_named_as_the_user_gave_it(project: Path) -> None:
    write(project, {"sub/main.mission": VALID})
    loaded = load(project / "sub" / "main.mission")
    assert loaded.root == str(project / "sub" / "main.mission")
    assert {s.span.file for s in loaded.statements} == {loaded.root}


def test_a_missing_root_file(project: Path) -> None:
    assert codes(load("nothing.mission")) == [("E024", "nothing.mission:1:1")]


def test_a_directory_is_not_a_mission_file(project: Path) -> None:
    (project / "dir.mission").mkdir()
    loaded = load("dir.mission")
    assert codes(loaded) == [("E024", "dir.mission:1:1")]
    assert "directory" in loaded.diagnostics[0].message


def test_a_device_is_not_read(project: Path) -> None:
    assert codes(load("/dev/zero")) == [("E024", "/dev/zero:1:1")]


def test_an_empty_file(project: Path) -> None:
    write(project, {"main.mission": ""})
    loaded = load("main.mission")
    assert codes(loaded) == [("E003", "main.mission:1:1")]
    assert loaded.diagnostics[0].message == "the mission file is empty"


def test_a_comment_only_file(project: Path) -> None:
    write(project, {"main.mission": "# nothing\n\n"})
    assert codes(load("main.mission")) == [("E003", "main.mission:1:1")]


def test_a_file_over_the_size_limit_is_refused_before_reading(
    project: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    write(project, {"main.mission": VALID})
    monkeypatch.setattr(limits, "MAX_FILE_BYTES", 10)
    loaded = load("main.mission")
    assert codes(loaded) == [("E004", "main.mission:1:1")]
    assert loaded.sources == {}


def test_a_nul_byte_means_binary(project: Path) -> None:
    write(project, {"main.mission": b"mission m\nradio\x00range 7\n"})
    assert codes(load("main.mission")) == [("E002", "main.mission:2:6")]


def test_many_control_characters_mean_binary(project: Path) -> None:
    write(project, {"main.mission": bytes(range(1, 9)) * 20})
    assert codes(load("main.mission")) == [("E002", "main.mission:1:1")]


def test_not_utf8_points_at_the_first_bad_byte(project: Path) -> None:
    write(project, {"main.mission": "mission m\n# \u00e9t\u00e9 ".encode() + b"\xff\n"})
    loaded = load("main.mission")
    assert codes(loaded) == [("E001", "main.mission:2:7")]
    assert "0xff" in loaded.diagnostics[0].message
    # The text is still kept (bad bytes replaced) so a renderer can show the line.
    assert loaded.sources["main.mission"].splitlines()[1] == "# \u00e9t\u00e9 \ufffd"


def test_a_utf8_bom_is_accepted_and_not_counted_in_columns(project: Path) -> None:
    write(project, {"main.mission": ("\ufeff" + VALID).encode()})
    loaded = load("main.mission")
    assert loaded.diagnostics == ()
    assert loaded.statements[0].span == Span("main.mission", 1, 1, 1, 10)
    assert not loaded.sources["main.mission"].startswith("\ufeff")


def test_a_syntax_error_is_a_diagnostic_and_the_source_is_kept(project: Path) -> None:
    write(project, {"main.mission": "mission m\nbase hb at (0 0)\n"})
    loaded = load("main.mission")
    assert codes(loaded) == [("E012", "main.mission:2:15")]
    assert loaded.statements == ()
    assert "main.mission" in loaded.sources


def test_load_text_parses_without_a_file() -> None:
    loaded = load_text(VALID, "editor.mission")
    assert loaded.diagnostics == ()
    assert loaded.statements[0].span.file == "editor.mission"


def test_load_text_refuses_includes() -> None:
    loaded = load_text(VALID + 'include "x.mission"\n', "editor.mission")
    assert codes(loaded) == [("E020", "editor.mission:7:1")]


# -- includes


def test_includes_are_expanded_in_place_after_the_include_statement(project: Path) -> None:
    write(
        project,
        {
            "main.mission": 'mission m\ninclude "parts/a.mission"\nradio range 7\n',
            "parts/a.mission": 'move range 3\ninclude "b.mission"\n',
            "parts/b.mission": "horizon 9\n",
        },
    )
    loaded = load("main.mission")
    assert loaded.diagnostics == ()
    assert origins(loaded) == [
        ("MissionDecl", "main.mission", 1),
        ("IncludeDecl", "main.mission", 2),
        ("RangeDecl", "parts/a.mission", 1),
        ("IncludeDecl", "parts/a.mission", 2),
        ("HorizonDecl", "parts/b.mission", 1),
        ("RangeDecl", "main.mission", 3),
    ]
    assert dict(loaded.includes) == {
        "main.mission": ("parts/a.mission",),
        "parts/a.mission": ("parts/b.mission",),
    }
    assert set(loaded.sources) == {"main.mission", "parts/a.mission", "parts/b.mission"}


def test_include_paths_are_relative_to_the_including_file_not_the_cwd(project: Path) -> None:
    write(
        project,
        {
            "proj/main.mission": 'mission m\ninclude "parts/a.mission"\n',
            "proj/parts/a.mission": 'include "../common.mission"\n',
            "proj/common.mission": "horizon 9\n",
        },
    )
    loaded = load("proj/main.mission")
    assert loaded.diagnostics == ()
    assert origins(loaded)[-1] == ("HorizonDecl", "proj/common.mission", 1)


def test_included_files_outside_the_cwd_are_named_by_absolute_paths(
    project: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    write(project, {"proj/main.mission": 'include "a.mission"\n', "proj/a.mission": "horizon 9\n"})
    (project / "elsewhere").mkdir()
    monkeypatch.chdir(project / "elsewhere")
    loaded = load("../proj/main.mission")
    assert loaded.root == "../proj/main.mission"
    assert origins(loaded)[-1] == ("HorizonDecl", str(project / "proj" / "a.mission"), 1)


def test_a_diamond_is_expanded_once(project: Path) -> None:
    write(
        project,
        {
            "main.mission": 'include "a.mission"\ninclude "b.mission"\n',
            "a.mission": 'include "common.mission"\n',
            "b.mission": 'include "./common.mission"\n',
            "common.mission": "horizon 9\n",
        },
    )
    loaded = load("main.mission")
    assert loaded.diagnostics == ()
    assert [o for o in origins(loaded) if o[0] == "HorizonDecl"] == [
        ("HorizonDecl", "common.mission", 1)
    ]
    assert loaded.includes["b.mission"] == ("common.mission",)


def test_a_cycle_is_reported_at_the_include_that_closes_it(project: Path) -> None:
    write(
        project,
        {
            "main.mission": 'mission m\ninclude "a.mission"\n',
            "a.mission": 'include "b.mission"\n',
            "b.mission": '\ninclude "a.mission"\n',
        },
    )
    loaded = load("main.mission")
    assert codes(loaded) == [("E021", "b.mission:2:1")]
    assert loaded.diagnostics[0].message == (
        "include cycle: main.mission -> a.mission -> b.mission -> a.mission"
    )


def test_a_file_including_itself_is_a_cycle(project: Path) -> None:
    write(project, {"main.mission": 'include "main.mission"\n'})
    assert codes(load("main.mission")) == [("E021", "main.mission:1:1")]


def test_an_absolute_include_is_refused(project: Path) -> None:
    write(project, {"main.mission": 'include "/etc/passwd"\n'})
    assert codes(load("main.mission")) == [("E022", "main.mission:1:1")]


def test_an_include_climbing_out_of_the_project_is_refused(project: Path) -> None:
    write(
        project,
        {"proj/main.mission": 'include "../secret.mission"\n', "secret.mission": "horizon 1\n"},
    )
    loaded = load("proj/main.mission")
    assert codes(loaded) == [("E022", "proj/main.mission:1:1")]
    assert "secret.mission" not in " ".join(loaded.sources)


def test_a_symlink_pointing_out_of_the_project_is_refused(project: Path) -> None:
    write(
        project, {"proj/main.mission": 'include "link.mission"\n', "secret.mission": "horizon 1\n"}
    )
    os.symlink(project / "secret.mission", project / "proj" / "link.mission")
    assert codes(load("proj/main.mission")) == [("E022", "proj/main.mission:1:1")]


def test_a_symlink_inside_the_project_is_followed(project: Path) -> None:
    write(
        project, {"main.mission": 'include "link.mission"\n', "parts/real.mission": "horizon 1\n"}
    )
    os.symlink(project / "parts" / "real.mission", project / "link.mission")
    loaded = load("main.mission")
    assert loaded.diagnostics == ()
    assert origins(loaded)[-1] == ("HorizonDecl", "link.mission", 1)


def test_only_mission_files_can_be_included(project: Path) -> None:
    write(project, {"main.mission": 'include "notes.txt"\n', "notes.txt": "horizon 1\n"})
    assert codes(load("main.mission")) == [("E025", "main.mission:1:1")]


def test_a_missing_included_file(project: Path) -> None:
    write(project, {"main.mission": 'mission m\ninclude "nope.mission"\n'})
    loaded = load("main.mission")
    assert codes(loaded) == [("E020", "main.mission:2:1")]
    assert loaded.diagnostics[0].message == "no such file: `nope.mission`"


def test_an_included_directory(project: Path) -> None:
    write(project, {"main.mission": 'include "d.mission"\n', "d.mission/x.mission": "horizon 1\n"})
    assert codes(load("main.mission")) == [("E024", "main.mission:1:1")]


def test_only_an_unreadable_root_is_flagged_as_unreadable(
    project: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # The flag tells "there is no mission to check" (a tool cannot run) from a
    # problem in a mission that was read, even when both have the code E024.
    (project / "dir.mission").mkdir()
    write(project, {"main.mission": VALID + 'include "dir.mission"\n', "bin.mission": b"\0"})
    for missing in ("nothing.mission", "dir.mission", "/dev/zero"):
        loaded = load(missing)
        assert loaded.unreadable_root is not None
        assert loaded.unreadable_root == loaded.diagnostics[0]
    including = load("main.mission")
    assert codes(including) == [("E024", "main.mission:7:1")]
    assert including.unreadable_root is None
    assert load("bin.mission").unreadable_root is None  # read, then refused: E002
    monkeypatch.setattr(limits, "MAX_FILE_BYTES", 10)
    assert load("main.mission").unreadable_root is None  # refused by size: E004


def test_an_included_file_may_be_empty(project: Path) -> None:
    write(project, {"main.mission": VALID + 'include "e.mission"\n', "e.mission": "# later\n"})
    assert load("main.mission").diagnostics == ()


def test_a_syntax_error_in_an_included_file_keeps_the_other_files(project: Path) -> None:
    write(
        project,
        {
            "main.mission": 'mission m\ninclude "bad.mission"\nhorizon 5\n',
            "bad.mission": "relay r1 (0, 0)\n",
        },
    )
    loaded = load("main.mission")
    assert codes(loaded) == [("E013", "bad.mission:1:10")]
    assert [o[0] for o in origins(loaded)] == ["MissionDecl", "IncludeDecl", "HorizonDecl"]


def _chain(project: Path, depth: int) -> None:
    files = {"main.mission": 'include "f1.mission"\n'}
    for level in range(1, depth + 1):
        files[f"f{level}.mission"] = (
            f'include "f{level + 1}.mission"\n' if level < depth else "horizon 1\n"
        )
    write(project, files)


def test_includes_may_nest_up_to_the_depth_limit(project: Path) -> None:
    _chain(project, limits.MAX_INCLUDE_DEPTH)
    loaded = load("main.mission")
    assert loaded.diagnostics == ()
    assert origins(loaded)[-1] == ("HorizonDecl", f"f{limits.MAX_INCLUDE_DEPTH}.mission", 1)


def test_includes_nested_deeper_than_the_limit(project: Path) -> None:
    _chain(project, limits.MAX_INCLUDE_DEPTH + 1)
    depth = limits.MAX_INCLUDE_DEPTH
    assert codes(load("main.mission")) == [("E023", f"f{depth}.mission:1:1")]


def test_too_many_included_files(project: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(limits, "MAX_INCLUDED_FILES", 2)
    lines = "".join(f'include "p{i}.mission"\n' for i in range(3))
    write(project, {"main.mission": lines, **{f"p{i}.mission": "" for i in range(3)}})
    assert codes(load("main.mission")) == [("E023", "main.mission:3:1")]


def test_loaded_statements_are_ast_nodes_with_include_decls_kept(project: Path) -> None:
    write(project, {"main.mission": 'include "a.mission"\n', "a.mission": "horizon 1\n"})
    first, second = load("main.mission").statements
    assert first == ast.IncludeDecl("a.mission", Span("main.mission", 1, 1, 1, 20))
    assert isinstance(second, ast.HorizonDecl)
