"""Benchmark of the language server: time from a change to its diagnostics on a 10^4-waypoint file.

Starts ``python -m uavdsl lsp`` as an editor would (stdio, pygls's own client),
opens a mission with 10^4 named waypoints, then sends whole-document changes
that alternately introduce and fix an unknown name, and measures the time from
each ``didChange`` to the ``publishDiagnostics`` for that version. In the same
run it times the analysis the server performs (load, check, lint of the same
text, in this process), so the table shows what the protocol adds on top of
the front end. The goal is 0.5 s per change; on a loaded machine compare the
ratio rather than the absolute times. Prints a table and writes
bench/results/lsp.json.

    python bench/bench_lsp.py [--waypoints 10000] [--changes 6]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from lsprotocol import types  # noqa: E402
from pygls.lsp.client import LanguageClient  # noqa: E402
from pygls.uris import from_fs_path  # noqa: E402

from uavdsl.lsp.analysis import analyse  # noqa: E402
from uavdsl.lsp.incremental import ParseCache  # noqa: E402

GOAL_S = 0.5
EDITS = {
    # a word typed on one line (the line count stays): only that statement is reparsed
    "edit a line": lambda text: text.replace("uav u2 at hb", "uav u2 at bh"),
    # a line inserted near the top: every statement below it moves
    "insert a line": lambda text: text.replace(
        "base hb at (0, 0)\n", "base hb at (0, 0)\nhorizon 60\n"
    ),
}


def big_mission(waypoints: int) -> str:
    side = max(1, round(waypoints**0.5))
    lines = ["mission big", "radio range 7", "move range 3", "base hb at (0, 0)"]
    lines += [f"waypoint w{i} at ({3 * (i % side)}, {3 * (i // side)})" for i in range(waypoints)]
    lines += ["target t1 at (30, 30)", "uav u1 at hb", "uav u2 at hb"]
    return "\n".join(lines) + "\n"


async def measure(path: Path, text: str, changes: int) -> dict[str, object]:
    client = LanguageClient("bench", "1")
    arrived: dict[int, tuple[float, int]] = {}
    waiting: dict[int, asyncio.Future] = {}

    @client.feature(types.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
    def published(params: types.PublishDiagnosticsParams) -> None:
        if params.version is not None:
            arrived[params.version] = (time.perf_counter(), len(params.diagnostics))
            future = waiting.pop(params.version, None)
            if future is not None and not future.done():
                future.set_result(None)

    async def until(version: int) -> None:
        if version not in arrived:
            waiting[version] = asyncio.get_running_loop().create_future()
            await asyncio.wait_for(waiting[version], 120)

    await client.start_io(sys.executable, "-m", "uavdsl", "lsp")
    await client.initialize_async(types.InitializeParams(capabilities=types.ClientCapabilities()))
    client.initialized(types.InitializedParams())
    uri = from_fs_path(str(path))
    started = time.perf_counter()
    client.text_document_did_open(
        types.DidOpenTextDocumentParams(types.TextDocumentItem(uri, "uavdsl", 1, text))
    )
    await until(1)
    open_s = arrived[1][0] - started
    latencies: dict[str, list[float]] = {kind: [] for kind in EDITS}
    counts = []
    version = 1
    for kind, edit in EDITS.items():
        for i in range(changes):
            version += 1
            edited = edit(text) if i % 2 == 0 else text  # then back
            sent = time.perf_counter()
            client.text_document_did_change(
                types.DidChangeTextDocumentParams(
                    types.VersionedTextDocumentIdentifier(uri=uri, version=version),
                    [types.TextDocumentContentChangeWholeDocument(text=edited)],
                )
            )
            await until(version)
            latencies[kind].append(arrived[version][0] - sent)
            counts.append(arrived[version][1])
    await client.shutdown_async(None)
    client.exit(None)
    await client.stop()
    return {"open_s": open_s, "change_s": latencies, "diagnostics": counts}


def _median_time(run, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        run()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _in_process(path: Path, text: str, edit) -> float:
    """The analysis the server runs after one edit, with its parse cache, in this process."""
    cache = ParseCache()
    analyse(str(path), text, cache)
    state = {"text": text}

    def step() -> None:
        state["text"] = edit(text) if state["text"] == text else text
        analyse(str(path), state["text"], cache)

    return _median_time(step)


def main() -> None:
    options = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    options.add_argument("--waypoints", type=int, default=10_000)
    options.add_argument("--changes", type=int, default=6)
    args = options.parse_args()
    text = big_mission(args.waypoints)
    with tempfile.TemporaryDirectory() as scratch:
        path = Path(scratch) / "big.mission"
        path.write_text(text, encoding="utf-8")
        analyse(str(path), text)  # build the parser once, as the server has
        full = _median_time(lambda: analyse(str(path), text))
        cached = {kind: _in_process(path, text, edit) for kind, edit in EDITS.items()}
        server = asyncio.run(measure(path, text, args.changes))
    rows = []
    for kind in EDITS:
        latencies = server["change_s"][kind]
        median = statistics.median(latencies)
        rows.append(
            {
                "edit": kind,
                "full_analysis_s": round(full, 3),
                "cached_analysis_s": round(cached[kind], 3),
                "change_to_diagnostics_median_s": round(median, 3),
                "change_to_diagnostics_max_s": round(max(latencies), 3),
                "over_full_analysis": round(median / full, 2),
                "goal_met": median <= GOAL_S,
            }
        )
    keys = list(rows[0])
    print(f"{args.waypoints} waypoints ({text.count(chr(10))} lines); goal {GOAL_S} s per change")
    print(" | ".join(keys))
    for row in rows:
        print(" | ".join(str(row[k]) for k in keys))
    print(f"open to first diagnostics: {server['open_s']:.3f} s")
    result = {
        "waypoints": args.waypoints,
        "lines": text.count("\n"),
        "goal_s": GOAL_S,
        "open_to_diagnostics_s": round(server["open_s"], 3),
        "rows": rows,
        "diagnostics_per_change": server["diagnostics"],
    }
    out = ROOT / "bench" / "results" / "lsp.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    print(f"wrote {out.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
