"""Statements that a mission may give once: the first counts, each repetition is E206."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Protocol

from uavdsl.diagnostics import Span
from uavdsl.grammar.ast import Statement

__all__ = ["first_of_each"]


class _Reporter(Protocol):
    def error(
        self, code: str, message: str, span: Span, help: str | None = None, notes: tuple = ()
    ) -> None: ...


def first_of_each(
    reporter: _Reporter,
    statements: Iterable[Statement],
    kind_of: Callable[[Statement], tuple[str, str] | None],
) -> dict[str, Statement]:
    """The first statement of each once-only kind; every later one is reported as E206.

    ``kind_of`` names a statement's kind and how a message quotes it
    (``("horizon", "`horizon`")``), or returns ``None`` for statements that
    may repeat.
    """
    first: dict[str, Statement] = {}
    for s in statements:
        named = kind_of(s)
        if named is None:
            continue
        kind, what = named
        if kind in first:
            reporter.error(
                "E206",
                f"{what} is given more than once",
                s.span,
                help="keep one of them",
                notes=((f"first {what} here", first[kind].span),),
            )
        else:
            first[kind] = s
    return first
