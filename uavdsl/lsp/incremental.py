"""Reparse only the statements an edit touched: the mission parser, applied to less text.

An editor changes a few lines at a time; reparsing a 10^4-statement file for
each keystroke is most of the time to its diagnostics. :class:`ParseCache`
keeps the last successful parse of a document and, for the next text, parses
with :func:`uavdsl.grammar.parser.parse` only the region of whole statements
around the changed lines, then moves the spans: the statements of the region
down to where the region starts, those after it by the number of lines the
edit added or removed. The result is the statements a full parse would give,
spans included (``tests/lsp/test_incremental.py`` compares both on random
edits). Whenever that is not certain, the cache parses everything:

- the previous text did not parse, or this is the first text;
- the region's text does not parse on its own (the edit may have opened a
  parenthesis or ended a line with a comma, so the statement goes on past the
  region; or it is a syntax error, which the full parse then locates);
- a ``mission`` line with a description on its next line is next to the
  region (the description is not inside the statement's span).
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Sequence

from uavdsl.diagnostics import MissionError, Span
from uavdsl.grammar import ast
from uavdsl.grammar.parser import parse

__all__ = ["ParseCache", "shift"]


_PLAIN = frozenset({str, int, float, bool, type(None)})
"""Field values without spans inside (names, numbers, strings)."""


def shift(value: object, lines: int) -> object:
    """``value`` (an AST node, a tuple of them, a span) moved down by ``lines`` lines.

    Moving every statement after an inserted line is the cost of an edit in a
    large file, so the frozen nodes are copied without their ``__init__`` (the
    copy has the same field values, only its spans moved), spans inline.
    """
    kind = type(value)
    if kind is Span:
        return _moved_span(value, lines)
    if kind is tuple:
        return tuple(shift(v, lines) for v in value)
    if not _is_node(kind):
        return value
    fields = {}
    for name, item in value.__dict__.items():
        item_kind = type(item)
        if item_kind is Span:
            item = _moved_span(item, lines)
        elif item_kind not in _PLAIN:
            item = shift(item, lines)
        fields[name] = item
    moved = object.__new__(kind)
    object.__setattr__(moved, "__dict__", fields)
    return moved


def _moved_span(span: Span, lines: int) -> Span:
    fields = dict(span.__dict__)
    fields["line"] += lines
    fields["end_line"] += lines
    moved = object.__new__(Span)
    object.__setattr__(moved, "__dict__", fields)
    return moved


@functools.cache
def _is_node(kind: type) -> bool:
    """A frozen dataclass whose fields live in its ``__dict__`` (every AST node)."""
    return dataclasses.is_dataclass(kind) and not hasattr(kind, "__slots__")


class ParseCache:
    """The last successful parse of one document; :meth:`parse` has the signature of ``parse``."""

    def __init__(self) -> None:
        self.path: str | None = None
        self.lines: list[str] | None = None
        self.statements: tuple[ast.Statement, ...] | None = None
        self.reparsed = 0
        """Lines parsed by the last call (all of them after a full parse), for tests and benches."""

    def parse(self, text: str, path: str) -> ast.MissionFile:
        lines = text.split("\n")
        statements = None
        if self.statements is not None and self.path == path and self.lines is not None:
            statements = self._incremental(self.lines, self.statements, lines, path)
        self.statements = None
        if statements is None:
            self.reparsed = len(lines)
            statements = parse(text, path).statements  # raises MissionError: nothing cached
        self.path, self.lines, self.statements = path, lines, statements
        return ast.MissionFile(path, statements)

    def _incremental(
        self,
        old: Sequence[str],
        statements: tuple[ast.Statement, ...],
        new: Sequence[str],
        path: str,
    ) -> tuple[ast.Statement, ...] | None:
        shortest = min(len(old), len(new))
        prefix = 0
        while prefix < shortest and old[prefix] == new[prefix]:
            prefix += 1
        if prefix == len(old) == len(new):
            self.reparsed = 0
            return statements
        suffix = 0
        while suffix < shortest - prefix and old[-1 - suffix] == new[-1 - suffix]:
            suffix += 1
        changed_lo, changed_hi = prefix, len(old) - suffix  # old lines [lo, hi), 0-based
        delta = len(new) - len(old)
        # The statements on the changed lines or on the lines just around them.
        touched = [
            i
            for i, s in enumerate(statements)
            if s.span.end_line - 1 >= changed_lo - 1 and s.span.line - 1 <= changed_hi
        ]
        first = touched[0] if touched else None
        last = touched[-1] if touched else None
        start = min(changed_lo, statements[first].span.line - 1) if touched else changed_lo
        end = max(changed_hi, statements[last].span.end_line) if touched else changed_hi
        for s in statements:  # a description is on the line after its mission's span
            described = isinstance(s, ast.MissionDecl) and s.description is not None
            if described and start - 1 <= s.span.end_line <= end + 1:
                return None
        region = "\n".join(new[start : end + delta])
        try:
            parsed = parse(region, path).statements
        except MissionError:
            return None
        self.reparsed = end + delta - start
        before = statements[:first] if touched else _before(statements, start)
        after = statements[last + 1 :] if touched else statements[len(before) :]
        moved = tuple(shift(s, start) for s in parsed)
        if delta:
            after = tuple(shift(s, delta) for s in after)
        return (*before, *moved, *after)


def _before(statements: tuple[ast.Statement, ...], line: int) -> tuple[ast.Statement, ...]:
    """The statements that end before 0-based ``line``."""
    count = 0
    while count < len(statements) and statements[count].span.end_line - 1 < line:
        count += 1
    return statements[:count]
