"""Checking mission files: analyze many paths, or load one checked mission.

The CLI (``uavdsl validate`` / ``uavdsl lint``) is a thin shell over
:func:`analyze`; every later stage (planner, checker, simulator, and the Python
API, :mod:`uavdsl.api`) gets its :class:`~uavdsl.model.Mission` from
:func:`load_checked`.

Roots. ``analyze`` accepts files and directories; a directory contributes every
``*.mission`` below it (recursively, sorted). A file that another file of the
same run includes (directly or not) is checked as part of its includer and is
not a root of its own, so a shared fragment without a ``mission`` line does not
produce a spurious E201. Files that include each other (a cycle, reported by
the loader) all stay roots.
"""

from __future__ import annotations

import dataclasses
import os
import stat
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from uavdsl.checks.lint import lint as lint_mission
from uavdsl.checks.resolve import CheckResult, check, sort_diagnostics
from uavdsl.diagnostics import Diagnostic, MissionError
from uavdsl.grammar.loader import LoadedMission, load
from uavdsl.model import Mission

__all__ = [
    "PathProblem",
    "FileReport",
    "Report",
    "analyze",
    "check_file",
    "check_loaded",
    "load_checked",
    "CheckedMissionError",
]

MISSION_SUFFIX = ".mission"


@dataclass(frozen=True)
class PathProblem:
    """A path given by the user that the tool could not use at all (exit code 2)."""

    path: str
    reason: str


@dataclass(frozen=True)
class FileReport:
    """The outcome for one root file: the checked mission (if any) and its diagnostics."""

    path: str
    mission: Mission | None
    diagnostics: tuple[Diagnostic, ...]
    files: tuple[str, ...]
    """The root and every file it includes, as the spans name them."""


@dataclass(frozen=True)
class Report:
    """Everything :func:`analyze` found, in a deterministic order."""

    files: tuple[FileReport, ...]
    problems: tuple[PathProblem, ...] = ()
    sources: Mapping[str, str] = field(default_factory=dict)

    @property
    def diagnostics(self) -> tuple[Diagnostic, ...]:
        """All diagnostics of all roots, sorted; one shared by two roots is listed once."""
        return sort_diagnostics(d for f in self.files for d in f.diagnostics)

    @property
    def error_count(self) -> int:
        return sum(1 for d in self.diagnostics if d.is_error)

    @property
    def warning_count(self) -> int:
        return sum(1 for d in self.diagnostics if not d.is_error)

    @property
    def file_count(self) -> int:
        return len({p for f in self.files for p in f.files})


def _discover(paths: Iterable[str | os.PathLike[str]]) -> tuple[list[str], list[PathProblem]]:
    """Expand directories into their ``*.mission`` files; collect unusable paths."""
    found: list[str] = []
    problems: list[PathProblem] = []
    for raw in paths:
        path = os.fspath(raw)
        try:
            mode = os.stat(path).st_mode
        except FileNotFoundError:
            problems.append(PathProblem(path, "no such file or directory"))
            continue
        except OSError as exc:
            problems.append(PathProblem(path, exc.strerror or "cannot be read"))
            continue
        if stat.S_ISDIR(mode):
            try:
                below = sorted(
                    str(p) for p in Path(path).rglob(f"*{MISSION_SUFFIX}") if p.is_file()
                )
            except OSError as exc:
                problems.append(PathProblem(path, exc.strerror or "cannot be listed"))
                continue
            if not below:
                problems.append(PathProblem(path, f"no {MISSION_SUFFIX} file in this directory"))
            found += below
        elif stat.S_ISREG(mode):
            found.append(path)
        else:
            problems.append(PathProblem(path, "not a regular file or a directory"))
    unique: dict[str, str] = {}
    for path in found:  # the same file named twice (``a.mission``, ``./a.mission``) once
        unique.setdefault(_real(path), path)
    return list(unique.values()), problems


def _real(path: str) -> str:
    return os.path.realpath(path)


def _closure(loaded: LoadedMission) -> set[str]:
    """Real paths of every file the root includes, directly or not (the root excluded)."""
    seen: set[str] = set()
    stack = list(loaded.includes.get(loaded.root, ()))
    while stack:
        f = stack.pop()
        if _real(f) in seen:
            continue
        seen.add(_real(f))
        stack += loaded.includes.get(f, ())
    seen.discard(_real(loaded.root))
    return seen


def _roots(loads: Sequence[LoadedMission]) -> list[LoadedMission]:
    """Drop candidates included by another candidate that they do not include back."""
    closures = {_real(lm.root): _closure(lm) for lm in loads}
    kept = []
    for lm in loads:
        me = _real(lm.root)
        included_by_other = any(
            me in inc and other not in closures[me]
            for other, inc in closures.items()
            if other != me
        )
        if not included_by_other:
            kept.append(lm)
    return kept


def _report(loaded: LoadedMission, with_lint: bool) -> FileReport:
    result: CheckResult = check(loaded)
    diags = result.diagnostics if with_lint else result.errors
    if with_lint and result.mission is not None:
        diags = sort_diagnostics([*diags, *lint_mission(result.mission)])
    files = tuple(dict.fromkeys([loaded.root, *loaded.sources]))
    return FileReport(loaded.root, result.mission, diags, files)


def check_file(path: str | os.PathLike[str], *, lint: bool = False) -> FileReport:
    """Load, check and (with ``lint``) lint the one mission file at ``path``, as given.

    Unlike :func:`analyze` there is no discovery: a directory or a missing file
    is reported as the loader's diagnostic.
    """
    return _report(load(os.fspath(path)), lint)


def analyze(paths: Iterable[str | os.PathLike[str]], *, lint: bool = False) -> Report:
    """Load, check and (with ``lint``) lint every mission under ``paths``.

    Without ``lint`` only errors are reported (whatever stage found them).

    Never raises for problems in the input: unusable paths become
    :class:`PathProblem` entries, problems in files become diagnostics. A root
    is unusable when the loader could not read it at all
    (``LoadedMission.unreadable_root``); a root that was read but includes a
    directory or an unreadable file has an ordinary E024 diagnostic.
    """
    candidates, problems = _discover(paths)
    loads = [load(p) for p in candidates]
    usable = []
    for lm in loads:
        # The loader says whether it could read the root at all; an E024 at an
        # `include` line of a root it did read is a problem in the mission (exit 1).
        if lm.unreadable_root is not None:
            problems.append(PathProblem(lm.root, lm.unreadable_root.message))
        else:
            usable.append(lm)
    files = tuple(_report(lm, lint) for lm in _roots(usable))
    sources: dict[str, str] = {}
    for lm in usable:
        sources.update(lm.sources)
    return Report(files, tuple(problems), sources)


class CheckedMissionError(MissionError):
    """A :class:`MissionError` that also carries the source texts, for rendering carets.

    ``uavdsl.checks.formats.text(err.diagnostics, err.sources)`` shows the lines.
    """

    def __init__(self, diagnostics: Sequence[Diagnostic], sources: Mapping[str, str]):
        super().__init__(diagnostics, sources)


def load_checked(path: str | os.PathLike[str]) -> Mission:
    """The checked mission in ``path``, or :class:`MissionError` with every error found.

    This is how every later stage gets a mission; the exception raised is a
    :class:`CheckedMissionError` (a ``MissionError`` with ``sources``). Warnings
    are not reported here
    (run :func:`analyze` with ``lint=True`` for them).
    """
    loaded = load(os.fspath(path))
    result = check(loaded)
    if result.mission is None:
        raise CheckedMissionError(result.errors, loaded.sources)
    return dataclasses.replace(result.mission, files=tuple(loaded.sources))


def check_loaded(loaded: LoadedMission, *, lint: bool = False) -> FileReport:
    """Check and (with ``lint``) lint a mission the caller has already loaded.

    For programs that load the text themselves, such as the language server
    (:func:`uavdsl.grammar.loader.load_buffer` for an editor's unsaved text):
    the same checks and diagnostics as ``uavdsl lint`` on that file.
    """
    return _report(loaded, lint)
