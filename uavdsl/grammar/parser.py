"""Mission text -> AST: parse one file into a :class:`~uavdsl.grammar.ast.MissionFile`.

Lark parses with the grammar of ``mission.lark`` and builds the AST nodes of
:mod:`uavdsl.grammar.ast` as it reduces each rule (callbacks in
:mod:`uavdsl.grammar.build`; no parse tree is built), giving every node the
span of the text it came from. Syntax errors become one located
:class:`~uavdsl.diagnostics.Diagnostic` (the first error in the file), raised
as :class:`~uavdsl.diagnostics.MissionError`; no Lark exception escapes.
"""

from __future__ import annotations

import threading

from lark import Token, UnexpectedInput

from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.grammar import ast
from uavdsl.grammar.build import Description
from uavdsl.grammar.errors import syntax_diagnostic
from uavdsl.grammar.syntax import TokenProblem, mission_parser

__all__ = ["parse", "token_span"]

_PARSE_LOCK = threading.Lock()
"""The parser and its AST builder are shared; the builder holds the file name of one parse."""


def parse(text: str, path: str) -> ast.MissionFile:
    """Parse the text of one mission file; ``path`` is used in every span.

    Includes are not followed here (see :func:`uavdsl.grammar.loader.load`).
    Safe to call from several threads (parses are serialised).

    Raises
    ------
    MissionError
        With exactly one diagnostic: the first syntax error in the text.
    """
    parser = mission_parser()
    failure: TokenProblem | UnexpectedInput | None = None
    with _PARSE_LOCK:
        parser.options.transformer.path = path
        try:
            statements = parser.parse(text)
        except (TokenProblem, UnexpectedInput) as error:
            failure = error
    if isinstance(failure, TokenProblem):
        raise MissionError(
            [
                Diagnostic(
                    failure.code,
                    failure.message,
                    token_span(path, failure.token),
                    help=failure.help,
                )
            ]
        ) from None
    if failure is not None:
        raise MissionError([syntax_diagnostic(failure, text, path)]) from None
    return ast.MissionFile(path, _attach_description(statements, path))


def token_span(path: str, token: Token) -> Span:
    """The span of one Lark token (Lark's columns are already 1-based, end exclusive)."""
    return Span(path, token.line, token.column, token.end_line, token.end_column)


def _attach_description(statements: list, path: str) -> tuple[ast.Statement, ...]:
    """Fold a description line into the ``mission`` statement directly above it.

    The description belongs to the mission, so the AST has no statement for
    it; a description anywhere else is an error (E017).
    """
    result: list[ast.Statement] = []
    for statement in statements:
        if not isinstance(statement, Description):
            result.append(statement)
            continue
        previous = result[-1] if result else None
        if isinstance(previous, ast.MissionDecl) and previous.description is None:
            result[-1] = ast.MissionDecl(previous.name, statement.text, previous.span)
            continue
        if isinstance(previous, ast.MissionDecl):
            message = "the mission already has a description"
        else:
            message = "a description string must directly follow the `mission` line"
        raise MissionError(
            [
                Diagnostic(
                    "E017",
                    message,
                    statement.span,
                    help='write it as `mission NAME` then `"description"` on the next line',
                )
            ]
        )
    return tuple(result)
