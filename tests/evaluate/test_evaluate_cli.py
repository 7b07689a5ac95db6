"""generate -> evaluate -> report through the command line, and bad inputs that lose no rows."""

from __future__ import annotations

import json
import shutil
import sys
from dataclasses import replace
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.support.evaluate_tasks import LIMITS
from uavdsl.cli.root import app
from uavdsl.evaluate.runs import FIELDS, TIMING_FIELDS, RunSpec, run_task, without_timing
from uavdsl.evaluate.store import default_store_path
from uavdsl.evaluate.summary import COUNTING_RULE
from uavdsl.evaluate.tables import read_rows

runner = CliRunner()


def _evaluate(suite: Path, out: Path, *extra: str):
    return runner.invoke(
        app,
        [
            "evaluate",
            str(suite),
            "--seeds",
            "0..0",
            "-o",
            str(out),
            "--workers",
            "1",
            *LIMITS,
            *extra,
        ],
    )


@pytest.fixture(scope="module")
def evaluated(suite: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("evaluated") / "results.csv"
    result = _evaluate(suite, out)
    assert result.exit_code == 0, result.output
    return out


def test_evaluate_writes_one_row_per_run_with_the_section_10_fields(
    evaluated: Path, reference_rows: list[dict]
) -> None:
    rows = read_rows(evaluated)
    assert len(rows) == 3 * 3 * 2  # missions x strategies x (replan on, off)
    assert list(rows[0]) == list(FIELDS)
    assert [without_timing(r) for r in rows] == [without_timing(r) for r in reference_rows]
    assert {(r["strategy"], r["replan"]) for r in rows} == {
        (s, p) for s in ("aware", "optimistic", "unaware") for p in (True, False)
    }
    assert all(r["status"] == "ok" and r["solve_seconds"] is not None for r in rows)


def test_evaluate_prints_the_summary_with_the_counting_rule(suite: Path, evaluated: Path) -> None:
    # Everything is in the store now: the rerun computes nothing and prints the same summary.
    result = _evaluate(suite, evaluated)
    assert result.exit_code == 0, result.output
    assert "18 from" in result.output and "0 computed" in result.output
    for label in ("aware", "unaware (hybrid)", "unaware (blind)", "vs unaware (blind)"):
        assert label in result.output
    assert COUNTING_RULE in result.output


def test_report_html_embeds_the_plots_and_the_claim(evaluated: Path, tmp_path: Path) -> None:
    out = tmp_path / "report.html"
    result = runner.invoke(app, ["report", str(evaluated), "-o", str(out)])
    assert result.exit_code == 0, result.output
    page = out.read_text(encoding="utf-8")
    assert page.count('src="data:image/png;base64,') == 4
    assert "paper&#x27;s claim" in page and "-30% to +0%" in page and "-100% to -50%" in page
    again = tmp_path / "again" / "report.html"
    assert runner.invoke(app, ["report", str(evaluated), "-o", str(again)]).exit_code == 0
    assert again.read_bytes() == out.read_bytes()


def test_report_markdown_writes_its_plots_beside_it(evaluated: Path, tmp_path: Path) -> None:
    out = tmp_path / "r.md"
    result = runner.invoke(app, ["report", str(evaluated), "-o", str(out)])
    assert result.exit_code == 0, result.output
    text = out.read_text(encoding="utf-8")
    for name in ("length", "staleness", "success", "claim"):
        png = tmp_path / f"r-{name}.png"
        assert f"]({png.name})" in text
        assert png.read_bytes().startswith(b"\x89PNG")
    assert "| unaware (blind) |" in text


@pytest.mark.parametrize("suffix", [".jsonl", ".parquet"])
def test_every_table_format_reads_back_the_same_rows(
    evaluated: Path, suite: Path, tmp_path: Path, suffix: str
) -> None:
    out = tmp_path / f"results{suffix}"
    shutil.copy(default_store_path(evaluated), default_store_path(out))
    result = _evaluate(suite, out)
    assert result.exit_code == 0, result.output
    assert read_rows(out) == read_rows(evaluated)


def test_no_timing_leaves_the_wall_clock_columns_out(evaluated: Path, suite: Path, tmp_path: Path):
    out = tmp_path / "results.csv"
    shutil.copy(default_store_path(evaluated), default_store_path(out))
    assert _evaluate(suite, out, "--no-timing").exit_code == 0
    header = out.read_text(encoding="utf-8").splitlines()[0].split(",")
    assert header == [f for f in FIELDS if f not in TIMING_FIELDS]


def test_a_results_file_of_another_format_is_refused_before_any_run(
    suite: Path, tmp_path: Path
) -> None:
    result = _evaluate(suite, tmp_path / "results.xlsx")
    assert result.exit_code == 2
    assert "unknown results format '.xlsx'; use .csv, .jsonl or .parquet" in result.output
    assert not default_store_path(tmp_path / "results.xlsx").exists()


def test_report_refuses_a_file_that_is_not_a_results_table(suite: Path, tmp_path: Path) -> None:
    fake = tmp_path / "results.csv"
    shutil.copy(next(suite.iterdir()), fake)
    result = runner.invoke(app, ["report", str(fake), "-o", str(tmp_path / "r.html")])
    assert result.exit_code == 2
    assert "not a uavdsl results table" in result.output
    broken = tmp_path / "results.jsonl"
    broken.write_text("{not json\n", encoding="utf-8")
    result = runner.invoke(app, ["report", str(broken), "-o", str(tmp_path / "r.html")])
    assert result.exit_code == 2 and "not a jsonl results table" in result.output
    result = runner.invoke(app, ["report", str(fake), "-o", str(tmp_path / "r.pdf")])
    assert result.exit_code == 2 and "the report is .html or .md" in result.output


def test_an_unreadable_mission_stops_the_evaluation_before_any_run_and_keeps_the_store(
    suite: Path, evaluated: Path, tmp_path: Path
) -> None:
    broken_suite = tmp_path / "suite"
    shutil.copytree(suite, broken_suite)
    (broken_suite / "zz_broken.mission").write_text(
        "mission broken\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0\n",
        encoding="utf-8",
    )
    out = tmp_path / "results.csv"
    store = default_store_path(out)
    shutil.copy(default_store_path(evaluated), store)
    before = store.read_bytes()
    result = _evaluate(broken_suite, out)
    assert result.exit_code == 2
    assert "zz_broken.mission:5:" in result.output and "^" in result.output
    assert "no run started" in result.output
    assert store.read_bytes() == before


def test_a_store_of_another_format_is_refused(suite: Path, tmp_path: Path) -> None:
    store = tmp_path / "runs.jsonl"
    store.write_text(json.dumps({"some": "thing"}) + "\n", encoding="utf-8")
    result = _evaluate(suite, tmp_path / "r.csv", "--store", str(store))
    assert result.exit_code == 2
    assert "not a uavdsl results store" in result.output


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--strategies", "aware,clever"], "unknown strategy clever"),
        (["--replan", "sometimes"], "choose both, on or off"),
        (["--network", "lossy"], "choose ideal, unreliable, file"),
        (["--seeds", "4..1"], "the range is empty"),
        (["--scheduler", "tcp://127.0.0.1:1"], "give --workers or --scheduler, not both"),
    ],
)
def test_bad_options_are_refused(suite: Path, tmp_path: Path, args: list[str], message: str):
    result = _evaluate(suite, tmp_path / "r.csv", *args)
    assert result.exit_code == 2
    assert message in result.output


def test_the_docs_describe_every_column_in_order() -> None:
    import re

    doc = (Path(__file__).resolve().parents[2] / "docs" / "evaluation.md").read_text("utf-8")
    rows_section = doc.split("### Rows", 1)[1].split("###", 1)[0]
    documented = [
        name
        for cell in re.findall(r"^\| (`[^|]+`) \|", rows_section, re.M)
        for name in re.findall(r"`([a-z_]+)`", cell)
    ]
    assert documented == list(FIELDS)


def test_without_pyarrow_parquet_is_refused_with_the_extra_to_install(
    suite: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setitem(sys.modules, "pyarrow", None)
    result = _evaluate(suite, tmp_path / "results.parquet")
    assert result.exit_code == 2
    assert "Parquet needs pyarrow: pip install 'uavdsl[eval]'" in result.output


def test_without_matplotlib_the_report_names_the_extra_to_install(
    evaluated: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    result = runner.invoke(app, ["report", str(evaluated), "-o", str(tmp_path / "r.html")])
    assert result.exit_code == 2
    assert "need matplotlib: pip install 'uavdsl[eval]'" in result.output


def test_a_network_this_build_cannot_simulate_is_refused_before_any_run(
    suite: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from uavdsl.evaluate import pipeline

    monkeypatch.setattr(pipeline, "SIMULATED_NETWORKS", ("ideal",))
    result = _evaluate(suite, tmp_path / "r.csv", "--network", "unreliable")
    assert result.exit_code == 2
    assert "simulates only ideal; no run started" in result.output
    assert not default_store_path(tmp_path / "r.csv").exists()


def test_an_unreliable_network_suite_is_evaluated_on_the_unreliable_network(
    tmp_path: Path,
) -> None:
    suite = tmp_path / "lossy"
    made = runner.invoke(
        app,
        ["generate", "-o", str(suite), "--count", "1", "--seed", "3", "--network", "unreliable"],
    )
    assert made.exit_code == 0, made.output
    out = tmp_path / "r.jsonl"
    result = _evaluate(suite, out, "--strategies", "aware", "--replan", "off", "--network", "file")
    assert result.exit_code == 0, result.output
    (row,) = [json.loads(line) for line in out.read_text(encoding="utf-8").splitlines()]
    assert row["network"] == "unreliable"
    assert row["status"] in ("ok", "failed"), row


def test_the_agents_budget_is_an_input_of_the_run_and_its_stops_are_counted(
    runs: list[RunSpec], reference_rows: list[dict]
) -> None:
    # The default budget leaves the run's key as it was, so older stores still resume.
    assert all(r["budget_hits"] == 0 for r in reference_rows)
    spec = next(s for s, r in zip(runs, reference_rows, strict=True) if r["explanations"])
    assert replace(spec, budget=None).key == spec.key != replace(spec, budget=1).key
    tight = run_task(replace(spec, budget=1))
    assert tight["status"] == "ok" and tight["budget_hits"] > 0
    assert tight["reproducible"] is True, "a budget hit does not depend on the machine"
