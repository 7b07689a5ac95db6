"""The docs never lie: their missions validate, their limits exist, their commands are the CI's."""

from __future__ import annotations

import re
from pathlib import Path

from typer.testing import CliRunner

from uavdsl.cli import app

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text(encoding="utf-8")
FENCE = re.compile(r"```[a-z]*\n(.*?)```", re.S)


def blocks() -> list[str]:
    return FENCE.findall(README)


def test_readme_mission_tour_validates(tmp_path: Path) -> None:
    missions = [b for b in blocks() if b.startswith("mission ")]
    assert missions, "the README shows a mission"
    for i, text in enumerate(missions):
        path = tmp_path / f"tour{i}.mission"
        path.write_text(text, encoding="utf-8")
        result = CliRunner().invoke(app, ["lint", "--strict", str(path)])
        assert result.exit_code == 0, result.output


def test_readme_broken_example_prints_what_the_readme_shows(tmp_path: Path, monkeypatch) -> None:
    shown = next(b for b in blocks() if b.startswith("$ uavdsl validate broken.mission"))
    expected = shown.split("\n", 1)[1]
    broken = (
        "mission demo\nradio range 7\nmove range 3\nbase hb at (0, 0)\n"
        "relay r1 at (0 6)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
    )
    (tmp_path / "broken.mission").write_text(broken, encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, ["validate", "broken.mission"])
    assert result.exit_code == 1
    assert expected.strip() in result.stdout


def test_ci_runs_exactly_the_readme_test_command() -> None:
    commands = [b.strip() for b in blocks() if b.strip().startswith("python3 -m pip install")]
    assert len(commands) == 2, "the quick start has two commands"
    test_command = commands[1]
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert test_command in ci.splitlines()


def test_readme_main_job_is_a_bundled_mission() -> None:
    first = next(b.strip() for b in blocks() if b.strip().startswith("python3 -m pip install"))
    mission = first.split()[-1]
    assert (ROOT / mission).is_file()


def test_every_limit_is_documented_in_the_language_reference() -> None:
    from uavdsl import limits

    reference = (ROOT / "docs" / "language.md").read_text(encoding="utf-8")
    for name in limits.__all__:
        assert f"| `{name}` |" in reference, f"{name} is missing from docs/language.md"


def test_the_language_tour_is_a_valid_mission(tmp_path: Path) -> None:
    reference = (ROOT / "docs" / "language.md").read_text(encoding="utf-8")
    missions = [b for b in FENCE.findall(reference) if b.startswith("mission ")]
    assert missions, "docs/language.md opens with a tour mission"
    for i, text in enumerate(missions):
        path = tmp_path / f"tour{i}.mission"
        path.write_text(text, encoding="utf-8")
        result = CliRunner().invoke(app, ["validate", str(path)])
        assert result.exit_code == 0, result.output


def test_the_language_tour_is_not_named_like_a_bundled_mission() -> None:
    reference = (ROOT / "docs" / "language.md").read_text(encoding="utf-8")
    tour = next(b for b in FENCE.findall(reference) if b.startswith("mission "))
    name = tour.split()[1]
    bundled = {p.stem for p in (ROOT / "missions").rglob("*.mission")}
    declared = {
        m.group(1)
        for p in (ROOT / "missions").rglob("*.mission")
        if (m := re.search(r"^mission (\w+)", p.read_text(encoding="utf-8"), re.M))
    }
    assert name not in bundled | declared


def test_every_code_the_package_can_report_is_in_the_diagnostics_doc() -> None:
    """Any `E`/`W`/`P` code written in the package's source has its section (all families)."""
    doc = (ROOT / "docs" / "diagnostics.md").read_text(encoding="utf-8")
    documented = set(re.findall(r"^### ([EWP]\d{3}) ", doc, re.M))
    used: set[str] = set()
    for path in (ROOT / "uavdsl").rglob("*.py"):
        used.update(re.findall(r"[\"']([EWP]\d{3})[\"']", path.read_text(encoding="utf-8")))
    assert used, "the package reports coded problems"
    assert sorted(used - documented) == []


OUTSIDE = re.compile(r"spec section|specification|shared/spec|the spec\b|spec's", re.I)


def _commands() -> list[list[str]]:
    import typer.main

    group = typer.main.get_command(app)
    return [[], *([name] for name in group.commands)]  # type: ignore[attr-defined]


def test_the_docs_never_point_outside_the_repository() -> None:
    for path in [ROOT / "README.md", *(ROOT / "docs").glob("*.md")]:
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            assert not OUTSIDE.search(line), f"{path.name}:{n}: {line}"


SOURCES = (".py", ".lp", ".lark", ".js", ".html", ".css", ".mission", ".md", ".toml")
"""Files whose comments and docstrings a reader of the repository reads."""


def test_the_sources_never_point_outside_the_repository() -> None:
    """Docstrings and comments cite the repository's own docs, as the docs do."""
    this = Path(__file__).resolve()
    for top in ("uavdsl", "missions", "bench", "tests"):
        for path in sorted((ROOT / top).rglob("*")):
            if path.suffix not in SOURCES or path.resolve() == this or not path.is_file():
                continue
            for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                assert not OUTSIDE.search(line), f"{path.relative_to(ROOT)}:{n}: {line}"


def test_the_cli_help_never_points_outside_the_repository() -> None:
    for command in _commands():
        result = CliRunner().invoke(app, [*command, "--help"], terminal_width=200)
        assert result.exit_code == 0, result.output
        assert not OUTSIDE.search(result.output), (command, result.output)


def _readme_rows() -> dict[str, str]:
    """The README's command table: command name -> its row."""
    rows = {}
    for line in README.splitlines():
        if m := re.match(r"\| `uavdsl (\w+)", line):
            rows[m.group(1)] = line
    return rows


def test_the_readme_command_table_lists_every_command_and_option() -> None:
    """Derived from the Typer app, so a command or option added later must be added there."""
    import typer.main

    group = typer.main.get_command(app)
    rows = _readme_rows()
    missing = []
    for name, command in sorted(group.commands.items()):  # type: ignore[attr-defined]
        if name not in rows:
            missing.append(f"command {name}")
            continue
        for param in command.params:
            for opt in param.opts:
                listed = re.search(rf"(?<![\w-]){re.escape(opt)}(?![\w-])", rows[name])
                if opt.startswith("--") and opt != "--help" and not listed:
                    missing.append(f"{name} {opt}")
    assert missing == [], "add to the README's command table: " + ", ".join(missing)


def test_the_quick_start_says_when_the_paper_s_relays_fail() -> None:
    mission = (ROOT / "missions" / "relay_failure.mission").read_text(encoding="utf-8")
    (step,) = re.findall(r"^at step (\d+): fail", mission, re.M)
    quick_start = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    assert f"failing at step {step}" in quick_start
    assert "'.[png]'" in quick_start
