"""Diagnostic codes of ``uavdsl render``: problems with its inputs other than the mission file.

The mission file's own problems keep the front end's codes. These cover the
plan document, the simulation trace, the step asked for and the PNG backend;
each is reported as a located :class:`~uavdsl.diagnostics.Diagnostic` (the
span points into the plan or trace file, or at the output file), never as a
traceback. ``bad`` and ``good`` are command lines here, not missions.
"""

from __future__ import annotations

from uavdsl.diagnostics import Rule
from uavdsl.plan import BAD_PLAN  # the plan document's own code, re-exported

__all__ = [
    "BAD_PLAN",
    "PLAN_MISMATCH",
    "BAD_TRACE",
    "TRACE_MISMATCH",
    "STEP_OUT_OF_RANGE",
    "NO_PNG_BACKEND",
    "BAD_OUTPUT",
    "NO_PLANNER",
    "BAD_OPTION",
    "RULES",
]

PLAN_MISMATCH = "E902"
BAD_TRACE = "E903"
TRACE_MISMATCH = "E904"
STEP_OUT_OF_RANGE = "E905"
NO_PNG_BACKEND = "E906"
BAD_OUTPUT = "E907"
NO_PLANNER = "E908"
BAD_OPTION = "E909"

RULES: tuple[Rule, ...] = (
    Rule(
        PLAN_MISMATCH,
        "plan-does-not-match-mission",
        "The plan is for another mission, or names UAVs that the mission does not have.",
        bad="uavdsl render other.mission --plan plan.json",
        good="uavdsl render m.mission --plan plan.json  # the mission the plan was made for",
    ),
    Rule(
        BAD_TRACE,
        "bad-trace",
        "The --trace file does not follow docs/trace-format.md (uavdsl-trace/1).",
        bad="uavdsl render m.mission --trace plan.json -o replay.html",
        good="uavdsl simulate m.mission --trace run.jsonl && "
        "uavdsl render m.mission --trace run.jsonl -o replay.html",
    ),
    Rule(
        TRACE_MISMATCH,
        "trace-does-not-match-mission",
        "The trace is of another mission, or names objects that the mission does not have.",
        bad="uavdsl render other.mission --trace run.jsonl -o replay.html",
        good="uavdsl render m.mission --trace run.jsonl -o replay.html",
    ),
    Rule(
        STEP_OUT_OF_RANGE,
        "step-out-of-range",
        "--step asks for a step that the plan's horizon or the trace does not have.",
        bad="uavdsl render m.mission --trace run.jsonl --step 99 -o step.svg",
        good="uavdsl render m.mission --trace run.jsonl --step 6 -o step.svg",
    ),
    Rule(
        NO_PNG_BACKEND,
        "no-png-backend",
        "A PNG was asked for but neither cairosvg (with the cairo library) nor chromium is "
        "available to rasterize the SVG.",
        bad="uavdsl render m.mission -o map.png  # on a machine without cairo or chromium",
        good="pip install 'uavdsl[png]' && uavdsl render m.mission -o map.png",
        explanation="Install the `png` extra (cairosvg) and the system cairo library "
        "(Debian: libcairo2), or chromium; or write an SVG instead.",
    ),
    Rule(
        BAD_OUTPUT,
        "unsupported-output",
        "The output cannot be written: its extension is not one the command writes, it is "
        "a file the command reads, or the combination of options asks for a picture "
        "that render cannot make.",
        bad="uavdsl render m.mission -o replay.html  # a replay needs --trace or --simulate",
        good="uavdsl render m.mission --trace run.jsonl -o replay.html",
        explanation="Every command that writes a file (`plan -o`, `simulate --trace`, "
        "`render -o`, `compile -o`) refuses an extension it does not write and any "
        "output that is one of its inputs (the mission, a file it includes, a plan or "
        "trace it reads, through symbolic or hard links), and writes atomically: a "
        "temporary file in the same directory, then a rename, so an interrupted run "
        "leaves the old file whole.",
    ),
    Rule(
        NO_PLANNER,
        "no-plan-to-draw",
        "--strategy or --simulate needs a plan, and the planner found none (or the mission "
        "is too large to plan).",
        bad="uavdsl render m.mission --strategy aware -o plan.svg  # horizon too short",
        good="uavdsl render m.mission --plan plan.json -o plan.svg",
    ),
    Rule(
        BAD_OPTION,
        "bad-option-value",
        "A command-line option has a value outside its documented range (every command).",
        bad="uavdsl simulate m.mission --seed 4294967296 --time-limit inf",
        good="uavdsl simulate m.mission --seed 7 --time-limit 5",
        explanation="`uavdsl/cli/options.py` checks every option's range in one place: "
        "`--seed` is an integer in 0..`MAX_SEED` (2^32 - 1), `--time-limit` a finite "
        "number of seconds greater than 0 and at most `MAX_TIME_LIMIT` (86400), `--step` "
        "an integer in 0..`MAX_HORIZON`, the agents' `--budget` (`simulate`, `evaluate`) a "
        "number of conflicts in 1..`MAX_BUDGET` (10^9).",
    ),
)
