"""Benchmark of the hardening reproductions of issue 14 (front end, documents, diagnostics).

Each row runs one reproduction of the adversarial probe in-process and
reports its time and its peak of traced Python memory (tracemalloc), next to
a small reference input measured in the same run, so the ratio shows whether
the cost grows linearly. Prints a table and writes bench/results/hardening.json.

    python bench/bench_hardening.py           # the probe's sizes
    python bench/bench_hardening.py --quick   # an eighth of them
"""

from __future__ import annotations

import contextlib
import json
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from uavdsl import documents, limits  # noqa: E402
from uavdsl.checks import formats  # noqa: E402
from uavdsl.checks.files import analyze  # noqa: E402
from uavdsl.diagnostics import Diagnostic, Span  # noqa: E402
from uavdsl.grammar.loader import load  # noqa: E402

HEAD = (
    "mission m\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
)


def _measure(work) -> tuple[float, int]:
    """Seconds of one untraced run, then the traced peak of a second run (tracemalloc is slow)."""
    t0 = time.perf_counter()
    work()
    seconds = time.perf_counter() - t0
    tracemalloc.start()
    try:
        work()
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    return seconds, peak


def _description(tmp: Path, chars: int) -> Path:
    path = tmp / f"desc{chars}.mission"
    path.write_text(HEAD.replace("mission m\n", f'mission m "{"d" * chars}"\n'), encoding="utf-8")
    return path


def _includes(tmp: Path, files: int, statements: int) -> Path:
    sub = tmp / f"inc{files}x{statements}"
    sub.mkdir()
    line = "relay r{} at (0, 1)\n"
    for f in range(files):
        (sub / f"p{f}.mission").write_text(
            "".join(line.format(f"r{f}_{i}") for i in range(statements)), encoding="utf-8"
        )
    root = sub / "m.mission"
    root.write_text(HEAD + "".join(f'include "p{f}.mission"\n' for f in range(files)), "utf-8")
    return root


def _waypoints(tmp: Path, lines: int, side: int) -> Path:
    path = tmp / f"wp{lines}.mission"
    body = "".join(
        f"waypoints from ({i}, 0) to ({i + side}, {side}) step 1\n" for i in range(lines)
    )
    path.write_text(HEAD + body, encoding="utf-8")
    return path


def _errors(count: int) -> tuple[list[Diagnostic], dict[str, str]]:
    source = "".join(f"relay r{i} at nowhere\n" for i in range(count))
    diags = [
        Diagnostic("E101", f"error {i}", Span("m.mission", i + 1, 1, i + 1, 6))
        for i in range(count)
    ]
    return diags, {"m.mission": source}


def main(quick: bool) -> None:
    scale = 8 if quick else 1
    rows: list[dict[str, object]] = []
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)

        def row(name: str, small, large, small_size: int, large_size: int) -> None:
            s_time, s_peak = _measure(small)
            l_time, l_peak = _measure(large)
            rows.append(
                {
                    "reproduction": name,
                    "small": small_size,
                    "large": large_size,
                    "small_s": round(s_time, 3),
                    "large_s": round(l_time, 3),
                    "time_ratio": round(l_time / max(s_time, 1e-9), 1),
                    "size_ratio": large_size // small_size,
                    "large_peak_mb": round(l_peak / 2**20, 1),
                }
            )

        big = limits.MAX_FILE_BYTES // scale - 200
        d_small, d_large = _description(tmp, big // 16), _description(tmp, big)
        row(
            "description string (chars)",
            lambda: load(d_small),
            lambda: load(d_large),
            big // 16,
            big,
        )

        # MAX_STATEMENTS is scaled down with the files, so the row runs in seconds: the
        # large mission's four files hold twice the limit, and loading stops after two.
        per_file = 40_000 // scale
        i_small, i_large = _includes(tmp, 1, per_file), _includes(tmp, 4, per_file)
        saved = limits.MAX_STATEMENTS
        limits.MAX_STATEMENTS = 2 * per_file - 1
        try:
            row(
                "4 includes, statements over the limit after 2 (files)",
                lambda: load(i_small),
                lambda: load(i_large),
                1,
                4,
            )
        finally:
            limits.MAX_STATEMENTS = saved

        w_small, w_large = _waypoints(tmp, 50, 200), _waypoints(tmp, 5000 // scale, 200)
        row(
            "overlapping waypoints lines (lines)",
            lambda: analyze([str(w_small)]),
            lambda: analyze([str(w_large)]),
            50,
            5000 // scale,
        )

        e_small, e_large = _errors(2_000), _errors(40_000)
        row(
            "text diagnostics (errors)",
            lambda: formats.text(*e_small),
            lambda: formats.text(*e_large),
            2_000,
            40_000,
        )
        row(
            "sarif diagnostics (errors)",
            lambda: formats.sarif(*e_small),
            lambda: formats.sarif(*e_large),
            2_000,
            40_000,
        )

        deep_small, deep_large = "[" * 30 + "]" * 30, "[" * 100_000 + "]" * 100_000

        def parse(text: str):
            with contextlib.suppress(documents.DocumentError):
                documents.parse_json(text)

        row(
            "nested JSON plan (depth)",
            lambda: parse(deep_small),
            lambda: parse(deep_large),
            30,
            100_000,
        )

        def zero():
            with contextlib.suppress(documents.DocumentError):
                documents.read_text("/dev/zero", limits.MAX_PLAN_BYTES)

        row("plan file /dev/zero (refused)", zero, zero, 1, 1)

    header = [
        "reproduction",
        "small",
        "large",
        "small_s",
        "large_s",
        "time_ratio",
        "size_ratio",
        "large_peak_mb",
    ]
    widths = [
        max(len(str(r[h])) for r in [dict(zip(header, header, strict=True)), *rows]) for h in header
    ]
    for r in [dict(zip(header, header, strict=True)), *rows]:
        print("  ".join(str(r[h]).ljust(w) for h, w in zip(header, widths, strict=True)))
    out = ROOT / "bench" / "results" / "hardening.json"
    out.write_text(json.dumps({"quick": quick, "rows": rows}, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main("--quick" in sys.argv[1:])
