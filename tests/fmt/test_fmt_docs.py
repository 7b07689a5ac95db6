"""docs/editors.md never lies: its formatting example is what `uavdsl fmt` does."""

from __future__ import annotations

import re
from pathlib import Path

import yaml
from typer.testing import CliRunner

from uavdsl.checks.files import analyze
from uavdsl.cli import app
from uavdsl.fmt import format_source

ROOT = Path(__file__).resolve().parents[2]
DOC = (ROOT / "docs" / "editors.md").read_text(encoding="utf-8")
FENCE = re.compile(r"```([a-z]*)\n(.*?)```", re.S)
BLOCKS = FENCE.findall(DOC)


def test_the_formatting_example_is_what_the_formatter_does(tmp_path: Path) -> None:
    before = next(body for lang, body in BLOCKS if lang == "text")
    after = next(body for lang, body in BLOCKS if lang == "mission")
    assert format_source(before) == after
    assert format_source(after) == after
    path = tmp_path / "demo.mission"
    path.write_text(after + "radio range 7\nmove range 3\ntarget t at (3, 0)\nuav u at hb\n")
    assert analyze([path]).error_count == 0


def test_every_uavdsl_command_the_doc_shows_exists() -> None:
    shell = "\n".join(body for lang, body in BLOCKS if lang == "sh")
    shown = set(re.findall(r"^uavdsl (\w+)", shell, re.M)) | set(re.findall(r"`uavdsl (\w+)", DOC))
    assert {"fmt", "lsp", "lint"} <= shown
    for command in shown:
        assert CliRunner().invoke(app, [command, "--help"]).exit_code == 0, command


def test_the_editor_snippets_start_the_server_command() -> None:
    lua = [body for lang, body in BLOCKS if lang == "lua"]
    assert len(lua) == 3
    assert all('{ "uavdsl", "lsp" }' in body for body in lua)


def test_the_pre_commit_snippet_names_the_hooks_that_exist() -> None:
    snippet = next(body for lang, body in BLOCKS if lang == "yaml")
    ids = {hook["id"] for hook in yaml.safe_load(snippet)[0]["hooks"]}
    hooks = {h["id"] for h in yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())}
    assert ids == {"uavdsl-lint", "uavdsl-fmt"} and ids <= hooks
