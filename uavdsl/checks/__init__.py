"""Stage 2: AST -> checked Mission; semantic errors (E1xx-E6xx) and lint warnings (W1xx).

The entry points most code needs:

- :func:`load_checked` -- the checked :class:`~uavdsl.model.Mission` in a file, or
  a :class:`~uavdsl.diagnostics.MissionError` with every error (every later
  stage gets its mission this way);
- :func:`analyze` -- files and directories to a :class:`Report` (the CLI's API);
- :func:`check` -- a loaded mission to a :class:`CheckResult`;
- :func:`lint` -- warnings about a checked mission;
- :mod:`uavdsl.checks.formats` -- text, JSON, GitHub and SARIF output.
"""

from __future__ import annotations

from uavdsl.checks.files import (
    CheckedMissionError,
    FileReport,
    PathProblem,
    Report,
    analyze,
    check_file,
    load_checked,
)
from uavdsl.checks.lint import lint
from uavdsl.checks.resolve import CheckResult, check, check_statements

check_mission = check
"""The name :mod:`uavdsl.model` uses for :func:`check`."""

__all__ = [
    "CheckResult",
    "CheckedMissionError",
    "FileReport",
    "PathProblem",
    "Report",
    "analyze",
    "check",
    "check_file",
    "check_mission",
    "check_statements",
    "lint",
    "load_checked",
]
