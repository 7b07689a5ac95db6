"""Mission text -> the same mission in the one canonical layout.

The formatter works on the token stream of each line (the grammar's own
terminals, :class:`~uavdsl.grammar.lexer.LayoutScanner`), not on the AST, so
it knows no statement by name: a statement added to the grammar tomorrow is
laid out by the same generic rules as the ones of today.

The rules:

- one space between tokens, except none after ``(``, none before ``)``,
  ``,``, ``:`` and ``%`` (so ``(3, 0)``, ``a, b``, ``at step 3: fail r1``,
  ``5%``), and none before the fraction of a decimal (``47.397742``);
  operators such as ``--`` and ``->`` get a space on both sides;
- statements start in column 1; a line that continues a statement (after a
  comma, or inside parentheses) is indented by four spaces; the description
  string on the line after ``mission NAME`` by two;
- a comment stays on its line, its text untouched: after the code with two
  spaces, or alone on its line at the indentation of the code around it;
- in a run of consecutive one-line declarations of the same kind
  (``KEYWORD NAME KEYWORD ...``, e.g. ``relay r1 at (3, 0)``), the names are
  padded so that what follows them (``at`` and the places) lines up;
- trailing white space is removed, blank lines between groups are capped at
  one, none at the start, the file ends with one line break; the file's line
  break style (``\\n`` or ``\\r\\n``) is kept.

A line that the scanner cannot lex is left byte for byte as it is.
:func:`format_text` applies the rules to any text; :func:`format_source`
formats a mission only when it parses, and refuses (:class:`FormatError`) a
result whose statements differ from the original's in anything but position.
Formatting is idempotent: ``format_text(format_text(t)) == format_text(t)``.
"""

from __future__ import annotations

import dataclasses
import functools
import re
from dataclasses import dataclass

from uavdsl.diagnostics import Span
from uavdsl.grammar.lexer import LayoutScanner
from uavdsl.grammar.parser import parse
from uavdsl.grammar.syntax import KEYWORDS, mission_parser

__all__ = ["FormatError", "format_text", "format_source", "meaning", "default_scanner"]

CONTINUATION_INDENT = " " * 4
DESCRIPTION_INDENT = " " * 2
COMMENT_GAP = " " * 2

_NO_SPACE_AFTER = frozenset({"("})
_NO_SPACE_BEFORE = frozenset({")", ",", ":", "%"})
_GLUED_KINDS = frozenset({"FRACTION"})
"""Terminals written against the token before them: ``47`` + ``.397742`` is one decimal."""
_LINE_BREAK = re.compile(r"\r?\n")
_BLANKS = " \t\f"


class FormatError(Exception):
    """The formatted text would not mean what the original means (a bug in the formatter)."""


@functools.cache
def default_scanner() -> LayoutScanner:
    """The scanner built from the terminals of the mission grammar (cached)."""
    return LayoutScanner(mission_parser().terminals)


@dataclass
class _Line:
    """One physical line on its way out: verbatim, blank, or tokens to lay out."""

    verbatim: str | None = None
    indent: str = ""
    code: list[str] = dataclasses.field(default_factory=list)
    kinds: list[str] = dataclasses.field(default_factory=list)
    comment: str | None = None
    single: bool = False
    """A whole statement on one line (neither continued nor continuing): may be aligned."""

    @property
    def blank(self) -> bool:
        return self.verbatim is None and not self.code and self.comment is None

    def render(self, pad: int = 0) -> str:
        if self.verbatim is not None:
            return self.verbatim
        words = list(self.code)
        if pad and len(words) > 1:
            words[1] = words[1].ljust(pad)
        body = _join(words, self.kinds)
        if self.comment is not None:
            body = f"{body}{COMMENT_GAP}{self.comment}" if body else self.comment
        return f"{self.indent}{body}" if body else ""


def _join(words: list[str], kinds: list[str]) -> str:
    parts: list[str] = []
    previous: str | None = None
    for word, kind in zip(words, kinds, strict=True):
        glued = word in _NO_SPACE_BEFORE or kind in _GLUED_KINDS
        if previous is not None and not (previous in _NO_SPACE_AFTER or glued):
            parts.append(" ")
        parts.append(word)
        previous = word
    return "".join(parts).rstrip(" ")  # a padded last word leaves no trailing space


def format_text(text: str, *, scanner: LayoutScanner | None = None) -> str:
    """``text`` in the canonical layout (not parsed: lines it cannot lex are kept as they are)."""
    scanner = scanner or default_scanner()
    newline = "\r\n" if "\r\n" in text[: text.find("\n") + 1 or None] else "\n"
    lines: list[_Line] = []
    depth = 0  # open parentheses
    continuing = False  # the previous code line leaves its statement open
    after_mission = False  # the last statement was a `mission NAME` line
    for raw in _LINE_BREAK.split(text):
        tokens = scanner.scan(raw)
        if tokens is None:
            lines.append(_Line(verbatim=raw))
            continuing = after_mission = False
            continue
        line = _Line()
        if tokens and tokens[-1][0] == "COMMENT":
            line.comment = tokens.pop()[1].rstrip(_BLANKS)
        line.kinds = [kind for kind, _ in tokens]
        line.code = [value for _, value in tokens]
        if not tokens:
            line.indent = CONTINUATION_INDENT if continuing else ""
            lines.append(line)
            continue
        if continuing:
            line.indent = CONTINUATION_INDENT
        elif after_mission and line.kinds == ["STRING"]:
            line.indent = DESCRIPTION_INDENT
        starts = not continuing
        for value in line.code:
            if value == "(":
                depth += 1
            elif value == ")" and depth:
                depth -= 1
        continuing = depth > 0 or line.code[-1] == ","
        line.single = starts and not continuing
        if starts:
            after_mission = line.code[0] == "mission" and not continuing
        lines.append(line)
    return newline.join(_aligned(_trimmed(lines))) + newline if _has_content(lines) else ""


def _has_content(lines: list[_Line]) -> bool:
    return any(not line.blank for line in lines)


def _trimmed(lines: list[_Line]) -> list[_Line]:
    """No blank line at the start or the end, and never two in a row."""
    kept: list[_Line] = []
    for line in lines:
        if line.blank and (not kept or kept[-1].blank):
            continue
        kept.append(line)
    while kept and kept[-1].blank:
        kept.pop()
    return kept


def _alignment_key(line: _Line) -> str | None:
    """The kind of declaration a line is, for alignment (``None``: not aligned)."""
    if not line.single or len(line.code) < 3:
        return None
    first, name, third = line.code[:3]
    if line.kinds[1] != "NAME" or first not in KEYWORDS or name in KEYWORDS:
        return None
    return first if third in KEYWORDS else None


def _aligned(lines: list[_Line]) -> list[str]:
    """Render the lines, padding the names of each run of same-kind declarations."""
    out: list[str] = []
    i = 0
    while i < len(lines):
        key = _alignment_key(lines[i])
        j = i + 1
        if key is not None:
            while j < len(lines) and _alignment_key(lines[j]) == key:
                j += 1
        run = lines[i:j]
        pad = max(len(line.code[1]) for line in run) if key is not None and len(run) > 1 else 0
        out.extend(line.render(pad) for line in run)
        i = j
    return out


def meaning(path: str, text: str) -> tuple:
    """What the statements of ``text`` say, positions left out (raises ``MissionError``)."""
    return tuple(_without_spans(s) for s in parse(text, path).statements)


def _without_spans(value: object) -> object:
    if isinstance(value, Span):
        return None
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return (type(value).__name__,) + tuple(
            _without_spans(getattr(value, f.name)) for f in dataclasses.fields(value)
        )
    if isinstance(value, tuple):
        return tuple(_without_spans(v) for v in value)
    return value


def format_source(text: str, path: str = "<text>") -> str:
    """The mission ``text`` in the canonical layout.

    Raises
    ------
    MissionError
        The text does not parse (its first syntax error); nothing is formatted.
    FormatError
        The layout would change the statements (never expected; a safety net).
    """
    before = meaning(path, text)
    formatted = format_text(text)
    if formatted != text:
        try:
            after = meaning(path, formatted)
        except Exception as error:  # noqa: BLE001 - any failure here is the formatter's fault
            raise FormatError(f"the formatted text no longer parses: {error}") from None
        if after != before:
            raise FormatError("the formatted text would change the mission's statements")
    return formatted
