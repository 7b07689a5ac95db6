"""One diagnostic record for every stage, from which every output format is rendered.

Every stage that can find a problem in user input (parser, checks, lint,
planner) reports it as a :class:`Diagnostic`. Renderers (text, JSON, GitHub
annotations, SARIF) live in :mod:`uavdsl.checks.formats` and never touch a rule.
"""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field

__all__ = ["Severity", "Span", "Diagnostic", "MissionError", "Rule"]


@dataclass(frozen=True, order=True)
class Span:
    """A region of a source file; lines and columns are 1-based, ends inclusive-exclusive.

    ``end_column`` is the column just after the last character, so a one-character
    token at column 5 has ``column=5, end_column=6``.
    """

    file: str
    line: int
    column: int
    end_line: int
    end_column: int

    @classmethod
    def point(cls, file: str, line: int = 1, column: int = 1) -> Span:
        """A zero-width span, for problems that concern a position rather than a token."""
        return cls(file, line, column, line, column)


class Severity(enum.StrEnum):
    ERROR = "error"
    WARNING = "warning"


@dataclass(frozen=True)
class Diagnostic:
    """A located problem: ``file:line:col: CODE message``.

    ``code`` is stable (``E101``, ``W201``, ...) and documented in
    ``docs/diagnostics.md``; ``help`` is an optional one-line suggestion.
    """

    code: str
    message: str
    span: Span
    severity: Severity = Severity.ERROR
    help: str | None = None
    notes: tuple[tuple[str, Span], ...] = field(default=())

    @property
    def is_error(self) -> bool:
        return self.severity is Severity.ERROR

    def sort_key(self) -> tuple:
        s = self.span
        return (s.file, s.line, s.column, self.code, self.message)


class MissionError(Exception):
    """Raised by a stage that cannot go on; carries the diagnostics that stopped it.

    ``sources`` maps file names to their text, when the stage read them, so that
    a renderer can show the offending line under each diagnostic.
    """

    def __init__(
        self,
        diagnostics: list[Diagnostic] | tuple[Diagnostic, ...],
        sources: Mapping[str, str] | None = None,
    ):
        self.diagnostics = tuple(diagnostics)
        self.sources: dict[str, str] = dict(sources or {})
        first = self.diagnostics[0] if self.diagnostics else None
        super().__init__(f"{first.code} {first.message}" if first else "mission error")


@dataclass(frozen=True)
class Rule:
    """A catalogue entry for one diagnostic code: the source of the docs and of SARIF rules.

    Each stage module (``uavdsl.grammar.codes``, ``uavdsl.checks.codes``, ...) exposes
    ``RULES: tuple[Rule, ...]``; ``bad`` and ``good`` are small missions (or fragments)
    that trigger the rule and its corrected form.
    """

    code: str
    name: str
    summary: str
    bad: str
    good: str
    explanation: str = ""
