"""Renderers: one function per output format, all from the same list of diagnostics.

None of them knows any rule (but their own, ``E910``: every format shows at most
``MAX_DIAGNOSTICS_PER_FILE`` diagnostics per file, then one that counts the
rest); the rule names and descriptions they show come from
:mod:`uavdsl.checks.catalogue`. Every renderer returns a string (the CLI prints
it), is deterministic, and accepts diagnostics in any order (it sorts them).

Formats:

- ``text``: ``path:line:col: CODE message``, the source line with carets under
  the span, then ``= help:`` and ``= note:`` lines (a note shows its own line).
- ``json``: a list of objects ``{code, name, severity, message, help, file,
  line, column, end_line, end_column, notes}``; ``notes`` is a list of
  ``{message, file, line, column, end_line, end_column}``. Columns count
  Unicode code points, 1-based; ``end_column`` is exclusive.
- ``github``: GitHub Actions workflow commands (``::error file=...::message``).
- ``sarif``: a SARIF 2.1.0 log with one run whose driver lists every rule of
  the catalogue.
"""

from __future__ import annotations

import os
import re
import unicodedata
import urllib.parse
from collections.abc import Callable, Iterable, Mapping
from pathlib import PurePath

from uavdsl import __version__, limits
from uavdsl.checks.catalogue import catalogue, default_severity
from uavdsl.diagnostics import Diagnostic, Rule, Severity, Span

__all__ = [
    "text",
    "escape_controls",
    "json",
    "github",
    "sarif",
    "RENDERERS",
    "FORMATS",
    "INFORMATION_URI",
    "SARIF_SCHEMA",
    "TOO_MANY",
    "RULES",
]

INFORMATION_URI = "https://github.com/uavdsl/uavdsl"
SARIF_SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"
_TAB = "    "


_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069\ufffe\uffff]")


def escape_controls(s: str) -> str:
    """``s`` with every control character shown as an escape (``\\x1b``), newlines and tabs kept.

    Whatever a diagnostic quotes from user input (a file name from the command
    line, an include path) reaches a terminal or a CI log: an escape sequence
    in it must be shown, not obeyed.
    """
    return _CONTROL.sub(_escape, s) if _CONTROL.search(s) else s


def _escape(found: re.Match[str]) -> str:
    code = ord(found.group())
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


TOO_MANY = "E910"

RULES: tuple[Rule, ...] = (
    Rule(
        TOO_MANY,
        "too-many-diagnostics",
        "More diagnostics than `MAX_DIAGNOSTICS_PER_FILE` in one file: the rest are counted.",
        bad="uavdsl lint generated.mission  # 300000 errors",
        good="uavdsl lint generated.mission  # fix the first ones, then run again",
        explanation="Every output format (text, json, github, sarif) shows at most "
        "`MAX_DIAGNOSTICS_PER_FILE` (200) diagnostics per file, in order, then one "
        "closing diagnostic saying how many more there are, so that a generated or "
        "garbled file cannot produce megabytes of output. Exit codes and counts still "
        "cover every diagnostic.",
    ),
)
"""The renderers' own code (collected by :mod:`uavdsl.checks.catalogue`)."""


def _ordered(diagnostics: Iterable[Diagnostic]) -> list[Diagnostic]:
    """Sorted, at most ``MAX_DIAGNOSTICS_PER_FILE`` per file, each file's excess counted."""
    cap = limits.MAX_DIAGNOSTICS_PER_FILE
    shown: list[Diagnostic] = []
    file: str | None = None
    kept = 0
    dropped: list[Diagnostic] = []
    for d in [*sorted(diagnostics, key=Diagnostic.sort_key), None]:
        if d is None or d.span.file != file:
            if dropped:
                shown.append(_more(dropped))
            if d is None:
                break
            file, kept, dropped = d.span.file, 0, []
        if kept < cap:
            shown.append(d)
            kept += 1
        else:
            dropped.append(d)
    return shown


def _more(dropped: list[Diagnostic]) -> Diagnostic:
    errors = sum(1 for d in dropped if d.is_error)
    counts = [
        f"{n} {kind}{'s' if n != 1 else ''}"
        for n, kind in ((errors, "error"), (len(dropped) - errors, "warning"))
        if n
    ]
    return Diagnostic(
        TOO_MANY,
        f"{len(dropped)} more diagnostics in this file not shown ({', '.join(counts)}); "
        f"at most {limits.MAX_DIAGNOSTICS_PER_FILE} are shown per file",
        Span.point(dropped[0].span.file, dropped[0].span.line, dropped[0].span.column),
        severity=Severity.ERROR if errors else Severity.WARNING,
    )


def _name(code: str) -> str:
    rule = catalogue().get(code)
    return rule.name if rule else ""


# -- text ------------------------------------------------------------------------------


class _Lines:
    """The lines of each source, split once per rendering (not once per diagnostic)."""

    def __init__(self, sources: Mapping[str, str]) -> None:
        self.sources = sources
        self.split: dict[str, list[str]] = {}

    def line(self, span: Span) -> str | None:
        lines = self.split.get(span.file)
        if lines is None:
            src = self.sources.get(span.file)
            if src is None:
                return None
            lines = self.split[span.file] = src.split("\n")
        if not 1 <= span.line <= len(lines):
            return None
        return lines[span.line - 1].removesuffix("\r")


def _display(ch: str) -> str:
    """How one source character is shown: tabs expanded, control characters made visible."""
    if ch == "\t":
        return _TAB
    if unicodedata.category(ch) in ("Cc", "Cf", "Cs", "Co", "Cn"):
        return "\N{REPLACEMENT CHARACTER}"
    return ch


def _width(s: str) -> int:
    """Terminal columns taken by shown text: East Asian wide characters take two."""
    return sum(
        0 if unicodedata.combining(c) else 2 if unicodedata.east_asian_width(c) in "WF" else 1
        for c in s
    )


_SNIPPET_CHARS = 120
"""Longest source line shown whole; a longer one is cut to this many characters around the span."""
_SNIPPET_BEFORE = 40
"""Characters of a cut line shown before the span's start."""


def _snippet(line: str, span: Span, number_width: int) -> list[str]:
    """The source line and a caret line under the span (at least one caret).

    A line longer than :data:`_SNIPPET_CHARS` (a minified JSON document, a
    generated mission) is shown as a window around the span, ``...`` marking
    what is cut, so one diagnostic stays a few lines long.
    """
    start = span.column - 1
    end = span.end_column - 1 if span.end_line == span.line else len(line)
    cut_before = cut_after = ""
    if len(line) > _SNIPPET_CHARS:
        first = max(0, min(start, len(line)) - _SNIPPET_BEFORE)
        last = first + _SNIPPET_CHARS
        cut_before = "..." if first > 0 else ""
        cut_after = "..." if last < len(line) else ""
        line = line[first:last]
        start, end = start - first + len(cut_before), min(end, last) - first + len(cut_before)
        line = cut_before + line + cut_after
    shown = [_display(c) for c in line]
    pad = _width("".join(shown[:start])) + max(0, start - len(line))
    carets = max(1, _width("".join(shown[start:end])))
    gutter = " " * number_width
    return [
        f"{gutter} |",
        f"{span.line:>{number_width}} | {''.join(shown)}".rstrip(),
        f"{gutter} | {' ' * pad}{'^' * carets}",
    ]


def _location(span: Span) -> str:
    return f"{span.file}:{span.line}:{span.column}"


def text(diagnostics: Iterable[Diagnostic], sources: Mapping[str, str] | None = None) -> str:
    """Human-readable, ruff/rustc style; ``sources`` maps file paths to their text."""
    lines = _Lines(sources or {})
    blocks = []
    for d in _ordered(diagnostics):
        spans = [d.span, *(s for _, s in d.notes)]
        width = max(len(str(s.line)) for s in spans)
        out = [escape_controls(f"{_location(d.span)}: {d.code} {d.message}")]
        line = lines.line(d.span)
        if line is not None:
            out += _snippet(line, d.span, width)
        if d.help:
            out.append(escape_controls(f"{' ' * width} = help: {d.help}"))
        for message, span in d.notes:
            out.append(escape_controls(f"{' ' * width} = note: {message}: {_location(span)}"))
            note_line = lines.line(span)
            if note_line is not None:
                out += _snippet(note_line, span, width)
        blocks.append("\n".join(out))
    return "".join(b + "\n\n" for b in blocks).removesuffix("\n")


# -- json ------------------------------------------------------------------------------


def _region(span: Span) -> dict[str, object]:
    return {
        "file": span.file,
        "line": span.line,
        "column": span.column,
        "end_line": span.end_line,
        "end_column": span.end_column,
    }


def json(diagnostics: Iterable[Diagnostic], sources: Mapping[str, str] | None = None) -> str:
    """A JSON list of diagnostic objects (see the module docstring for the keys)."""
    items = [
        {
            "code": d.code,
            "name": _name(d.code),
            "severity": str(d.severity),
            "message": d.message,
            "help": d.help,
            **_region(d.span),
            "notes": [{"message": m, **_region(s)} for m, s in d.notes],
        }
        for d in _ordered(diagnostics)
    ]
    import json as _json  # only the JSON and SARIF outputs need it, not the text one

    return _json.dumps(items, indent=2, ensure_ascii=False) + "\n"


# -- github ----------------------------------------------------------------------------


def _escape_data(s: str) -> str:
    """Escape a workflow command's message (GitHub's rules for command data, controls shown)."""
    escaped = s.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")
    return escape_controls(escaped)


def _escape_property(s: str) -> str:
    """Escape a workflow command property value: data rules plus ``:`` and ``,``."""
    return _escape_data(s).replace(":", "%3A").replace(",", "%2C")


def github(diagnostics: Iterable[Diagnostic], sources: Mapping[str, str] | None = None) -> str:
    """One ``::error`` / ``::warning`` workflow command per diagnostic."""
    lines = []
    for d in _ordered(diagnostics):
        s = d.span
        props = ",".join(
            f"{k}={_escape_property(str(v))}"
            for k, v in (
                ("file", s.file),
                ("line", s.line),
                ("col", s.column),
                ("endLine", s.end_line),
                ("endColumn", s.end_column),
                ("title", f"{d.code} {_name(d.code)}".rstrip()),
            )
        )
        message = d.message
        if d.help:
            message += f"\nhelp: {d.help}"
        for m, span in d.notes:
            message += f"\nnote: {m}: {_location(span)}"
        kind = "error" if d.is_error else "warning"
        lines.append(f"::{kind} {props}::{_escape_data(message)}")
    return "".join(line + "\n" for line in lines)


# -- sarif -----------------------------------------------------------------------------


def _uri(path: str) -> str:
    """An artifact URI: relative paths as relative references, absolute ones as file URIs."""
    if os.path.isabs(path):
        return PurePath(path).as_uri()
    return urllib.parse.quote(path.replace(os.sep, "/"))


def _sarif_region(span: Span) -> dict[str, int]:
    return {
        "startLine": span.line,
        "startColumn": span.column,
        "endLine": span.end_line,
        "endColumn": span.end_column,
    }


def _sarif_level(severity: Severity) -> str:
    return "error" if severity is Severity.ERROR else "warning"


def sarif(diagnostics: Iterable[Diagnostic], sources: Mapping[str, str] | None = None) -> str:
    """A SARIF 2.1.0 log: one run, every catalogue rule, one result per diagnostic."""
    rules = list(catalogue().values())
    index = {r.code: i for i, r in enumerate(rules)}
    descriptors = [
        {
            "id": r.code,
            "name": r.name,
            "shortDescription": {"text": r.summary},
            "fullDescription": {"text": r.explanation or r.summary},
            "help": {
                "text": f"{r.summary}\n\nBad:\n{r.bad}\nGood:\n{r.good}",
                "markdown": f"{r.summary}\n\nBad:\n\n```\n{r.bad}```\n\nGood:\n\n```\n{r.good}```",
            },
            "defaultConfiguration": {"level": _sarif_level(default_severity(r.code))},
        }
        for r in rules
    ]
    results = []
    for d in _ordered(diagnostics):
        text_ = d.message + (f"\nhelp: {d.help}" if d.help else "")
        result: dict[str, object] = {"ruleId": d.code}
        if d.code in index:
            result["ruleIndex"] = index[d.code]
        result.update(
            level=_sarif_level(d.severity),
            message={"text": text_},
            locations=[_sarif_location(d.span)],
        )
        if d.notes:
            result["relatedLocations"] = [
                {**_sarif_location(s), "id": i, "message": {"text": m}}
                for i, (m, s) in enumerate(d.notes)
            ]
        results.append(result)
    log = {
        "$schema": SARIF_SCHEMA,
        "version": "2.1.0",
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "uavdsl",
                        "version": __version__,
                        "informationUri": INFORMATION_URI,
                        "rules": descriptors,
                    }
                },
                "columnKind": "unicodeCodePoints",
                "results": results,
            }
        ],
    }
    import json as _json

    return _json.dumps(log, indent=2, ensure_ascii=False) + "\n"


def _sarif_location(span: Span) -> dict[str, object]:
    return {
        "physicalLocation": {
            "artifactLocation": {"uri": _uri(span.file)},
            "region": _sarif_region(span),
        }
    }


Renderer = Callable[[Iterable[Diagnostic], Mapping[str, str] | None], str]

RENDERERS: Mapping[str, Renderer] = {"text": text, "json": json, "github": github, "sarif": sarif}
FORMATS: tuple[str, ...] = tuple(RENDERERS)
