"""`uavdsl generate`: seeded families that validate and lint cleanly, byte for byte reproducible."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from uavdsl.checks.lint import lint
from uavdsl.checks.resolve import check
from uavdsl.cli.root import app
from uavdsl.evaluate.generate import (
    RADIO_RANGE,
    RELAY_DENSITIES,
    FamilyParameters,
    generate_mission,
)
from uavdsl.grammar.loader import load_text

runner = CliRunner()


def _diagnostics(text: str, name: str = "m.mission") -> list:
    result = check(load_text(text, name))
    found = list(result.diagnostics)
    if result.mission is not None:
        found += lint(result.mission)
    return found


def _points(text: str, kind: str) -> list[tuple[int, int]]:
    return [
        (int(x), int(y)) for x, y in re.findall(rf"^{kind} \w+ at \((-?\d+), (-?\d+)\)", text, re.M)
    ]


@pytest.mark.parametrize("relays", RELAY_DENSITIES)
def test_every_generated_mission_validates_and_lints_cleanly(relays: str) -> None:
    # 3 densities x 2 sizes x 60 seeds = 360 missions, with the widest ranges of counts.
    for size in ((6, 6), (15, 12)):
        params = FamilyParameters(
            size=size, relays=relays, uavs=(1, 4), targets=(1, 6), failures=(0, 6)
        )
        for seed in range(60):
            m = generate_mission(params, seed, seed % 7)
            assert _diagnostics(m.text, m.filename) == [], m.text


def test_the_same_arguments_give_the_same_bytes(tmp_path: Path) -> None:
    args = ["--count", "5", "--seed", "11", "--failures", "1..3", "--relays", "dense"]
    for out in ("a", "b"):
        result = runner.invoke(app, ["generate", "-o", str(tmp_path / out), *args])
        assert result.exit_code == 0, result.output
    a = sorted((tmp_path / "a").iterdir())
    b = sorted((tmp_path / "b").iterdir())
    assert [p.name for p in a] == [p.name for p in b] and len(a) == 5
    assert all(x.read_bytes() == y.read_bytes() for x, y in zip(a, b, strict=True))


def test_a_smaller_count_is_a_prefix_of_a_larger_one(tmp_path: Path) -> None:
    for count in ("2", "4"):
        args = ["generate", "-o", str(tmp_path / count), "--count", count, "--seed", "4"]
        assert runner.invoke(app, args).exit_code == 0
    small = sorted((tmp_path / "2").iterdir())
    assert len(small) == 2 and len(list((tmp_path / "4").iterdir())) == 4
    assert all(p.read_bytes() == (tmp_path / "4" / p.name).read_bytes() for p in small)


def test_other_seeds_give_other_missions() -> None:
    texts = {generate_mission(FamilyParameters(), s, 0).text for s in range(20)}
    assert len(texts) == 20


def _beyond_reach(text: str) -> list[bool]:
    fixed = [(0, 0), *_points(text, "relay")]
    return [all(math.dist(t, f) > RADIO_RANGE for f in fixed) for t in _points(text, "target")]


def test_the_beyond_share_places_targets_out_of_every_fixed_nodes_radio_range() -> None:
    for seed in range(30):
        far = _beyond_reach(generate_mission(FamilyParameters(beyond=1.0), seed, 0).text)
        near = _beyond_reach(generate_mission(FamilyParameters(beyond=0.0), seed, 0).text)
        assert all(far) and not any(near)


def test_failures_are_scripted_events_within_the_requested_range() -> None:
    kinds = set()
    for seed in range(40):
        text = generate_mission(FamilyParameters(failures=(2, 3), uavs=(2, 3)), seed, 0).text
        events = re.findall(r"^at step \d+: (\w+)", text, re.M)
        assert 1 <= len(events) <= 3  # a draw with no feasible event left is skipped
        kinds.update(events)
    assert kinds == {"fail", "repair", "abort", "lose"}


def test_no_failures_means_no_events() -> None:
    text = generate_mission(FamilyParameters(failures=(0, 0)), 1, 0).text
    assert "at step" not in text


def test_unreliable_network_statements_follow_the_language_syntax() -> None:
    text = generate_mission(FamilyParameters(network="unreliable", relays="dense"), 2, 0).text
    assert re.search(r"^network bandwidth [1-3]$", text, re.M)
    assert re.search(r"^network loss \d+% to \d+%$", text, re.M)
    assert re.search(r"^picture size [1-3]$", text, re.M)
    assert re.search(r"^traffic r\d+ -> hb rate 1$", text, re.M)
    for seed in range(30):
        m = generate_mission(FamilyParameters(network="unreliable"), seed, 0)
        assert _diagnostics(m.text, m.filename) == [], m.text


def test_generated_files_say_how_to_regenerate_them(tmp_path: Path) -> None:
    result = runner.invoke(app, ["generate", "-o", str(tmp_path), "--count", "1", "--seed", "9"])
    assert result.exit_code == 0
    text = (tmp_path / "gen_s9_0000.mission").read_text(encoding="utf-8")
    assert "seed 9, mission 0" in text and "--relays sparse" in text


@pytest.mark.parametrize(
    ("option", "value", "message"),
    [
        ("--uavs", "3..1", "empty"),
        ("--targets", "two", "A..B"),
        ("--relays", "many", "relays must be one of"),
        ("--size", "12", "W,H"),
        ("--size", "200,200", "size must be"),
        ("--beyond", "1.5", "between 0 and 1"),
        ("--network", "lossy", "network must be one of"),
    ],
)
def test_bad_parameters_are_refused_with_a_clear_message(
    tmp_path: Path, option: str, value: str, message: str
) -> None:
    result = runner.invoke(app, ["generate", "-o", str(tmp_path / "s"), option, value])
    assert result.exit_code == 2
    assert message in result.output
    assert not (tmp_path / "s").exists()


def test_the_docs_list_every_generator_option_and_only_those() -> None:
    from typer.main import get_command

    doc = (Path(__file__).resolve().parents[2] / "docs" / "evaluation.md").read_text("utf-8")
    documented = set(re.findall(r"^\| `(--[a-z]+)", doc, re.M))
    command = get_command(app).commands["generate"]  # type: ignore[attr-defined]
    options = {o for p in command.params for o in p.opts if o.startswith("--")} - {"--output"}
    assert documented == options
