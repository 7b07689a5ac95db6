"""Benchmark of start-up: the process CPU time of short commands, beside the bare interpreter.

Every command is a fresh process (``python -m uavdsl ...``); its CPU time
(user + system, from ``resource.getrusage`` of the children) is the figure,
steadier than wall clock on a shared machine. Rounds alternate the commands
(and the trees, with ``--against``) so that a busy moment hits all of them;
with ``--against`` the median of the round-by-round differences is reported
too, which a change of a few milliseconds needs on a busy machine.

    python bench/bench_startup.py [--rounds N] [--python PATH] [--against REV]

``--python`` runs another interpreter (a fresh venv with ``pip install .`` is
what a user has: fewer site packages than a development environment);
``--against REV`` also runs the tree of commit REV (a temporary git worktree,
on ``PYTHONPATH``), for a before/after measured in one run. Writes
bench/results/startup.json.

Each tree's bytecode is compiled (``compileall``, by the measured interpreter)
before the rounds, as ``pip install`` does for a user: without it a fresh
worktree, or any run under ``PYTHONDONTWRITEBYTECODE=1``, would compile every
module from source in every process (about 70 ms more for ``uavdsl validate``,
min of 15 rounds) and differently in each tree.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MISSION = ROOT / "missions" / "relay_failure.mission"
COMMANDS = {
    "python -c pass": ["-c", "pass"],
    "uavdsl --version": ["-m", "uavdsl", "--version"],
    "uavdsl validate": ["-m", "uavdsl", "validate", str(MISSION)],
    "uavdsl lint": ["-m", "uavdsl", "lint", str(MISSION)],
}


def cpu_seconds(python: str, args: list[str], tree: Path) -> float:
    """The CPU time of one process running ``python args`` on the uavdsl of ``tree``."""
    env = dict(os.environ, PYTHONPATH=str(tree))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([python, *args], env=env, cwd=tree, check=True, capture_output=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def compile_bytecode(python: str, tree: Path) -> None:
    """Write the ``.pyc`` files of ``tree``'s package, so that no round compiles source."""
    subprocess.run(
        [python, "-m", "compileall", "-q", str(tree / "uavdsl")], check=True, capture_output=True
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--python", default=sys.executable)
    parser.add_argument("--against", help="also measure the tree of this commit")
    args = parser.parse_args()
    trees: dict[str, Path] = {"this tree": ROOT}
    scratch = None
    if args.against:
        scratch = tempfile.mkdtemp(prefix="uavdsl-startup-")
        worktree = Path(scratch) / "tree"
        subprocess.run(
            ["git", "worktree", "add", "--detach", str(worktree), args.against],
            cwd=ROOT,
            check=True,
            capture_output=True,
        )
        trees = {args.against: worktree, "this tree": ROOT}
    samples: dict[tuple[str, str], list[float]] = {(t, c): [] for t in trees for c in COMMANDS}
    try:
        for tree in trees.values():
            compile_bytecode(args.python, tree)
        for number in range(args.rounds):
            # Every other round the other tree goes first, so that neither always
            # follows the other's process.
            order = list(trees.items()) if number % 2 == 0 else list(reversed(trees.items()))
            for tree_name, tree in order:
                for name, command in COMMANDS.items():
                    samples[tree_name, name].append(cpu_seconds(args.python, command, tree))
    finally:
        if scratch is not None:
            subprocess.run(
                ["git", "worktree", "remove", "--force", str(Path(scratch) / "tree")],
                cwd=ROOT,
                check=False,
                capture_output=True,
            )
    rows = []
    print(f"python: {args.python}; {args.rounds} rounds; process CPU seconds (user + system)")
    print("| tree | command | median | min | max |")
    print("|---|---|---:|---:|---:|")
    for (tree_name, name), values in samples.items():
        row = {
            "tree": tree_name,
            "command": name,
            "median": round(statistics.median(values), 3),
            "min": round(min(values), 3),
            "max": round(max(values), 3),
        }
        rows.append(row)
        print(
            f"| {tree_name} | {name} | {row['median']:.3f} | {row['min']:.3f} | {row['max']:.3f} |"
        )
    document: dict[str, object] = {"python": args.python, "rounds": args.rounds, "rows": rows}
    if args.against:
        document["paired"] = paired_differences(samples, args.against)
    out = ROOT / "bench" / "results" / "startup.json"
    out.write_text(json.dumps(document, indent=2) + "\n")
    print(f"wrote {out.relative_to(ROOT)}")


def paired_differences(
    samples: dict[tuple[str, str], list[float]], against: str
) -> list[dict[str, object]]:
    """Per command, this tree minus ``against`` round by round: steadier than two medians.

    A busy moment slows both trees of a round alike, so the median of the
    differences shows a change of a few milliseconds that the spread of
    either tree's own figures hides.
    """
    rows: list[dict[str, object]] = []
    print(f"| command | this tree - {against}: median difference | rounds this tree was faster |")
    print("|---|---:|---:|")
    for name in COMMANDS:
        mine, theirs = samples["this tree", name], samples[against, name]
        diffs = [a - b for a, b in zip(mine, theirs, strict=True)]
        row = {
            "command": name,
            "median_difference": round(statistics.median(diffs), 3),
            "faster_rounds": sum(d < 0 for d in diffs),
            "rounds": len(diffs),
        }
        rows.append(row)
        print(f"| {name} | {row['median_difference']:+.3f} | {row['faster_rounds']}/{len(diffs)} |")
    return rows


if __name__ == "__main__":
    main()
