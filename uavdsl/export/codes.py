"""Diagnostic codes of ``uavdsl export`` beyond the mission's and the plan's own (E921-E922).

``bad`` and ``good`` are command lines here, not missions.
"""

from __future__ import annotations

from uavdsl.diagnostics import Rule

__all__ = ["NOT_GEO_REFERENCED", "BAD_EXPORT_OUTPUT", "RULES"]

NOT_GEO_REFERENCED = "E921"
BAD_EXPORT_OUTPUT = "E922"

RULES: tuple[Rule, ...] = (
    Rule(
        NOT_GEO_REFERENCED,
        "not-geo-referenced",
        "The mission has no `origin`, so its plan cannot be placed on Earth and exported.",
        bad="uavdsl export missions/relay_failure.mission --format qgc -o out/",
        good="uavdsl export missions/relay_failure_geo.mission --format qgc -o out/",
        explanation="Export needs to know where grid point (0, 0) is and how large a grid "
        "unit is: add `origin LATITUDE, LONGITUDE` and `cell N m` to the mission "
        "(docs/export.md). The diagnostic points at the `mission` statement and its help line "
        "shows the two statements to add.",
    ),
    Rule(
        BAD_EXPORT_OUTPUT,
        "bad-export-output",
        "The export's output is not of the right kind: a file where a directory is needed, "
        "or a directory that cannot be created.",
        bad="uavdsl export m.mission --format qgc -o m.geojson",
        good="uavdsl export m.mission --format qgc -o out/",
        explanation="With `--format qgc` or `wpl` the output is a directory (created if "
        "missing) holding one file per UAV; with `geojson` it is one file, or `-` for "
        "standard output. Like every command that writes, the export never writes over "
        "an input (the mission, a file it includes, the `--plan` file) and writes every "
        "file atomically: that refusal is E907. Also used for `--plan` given together "
        "with `--strategy`.",
    ),
)
