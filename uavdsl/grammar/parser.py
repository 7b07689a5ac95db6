"""Mission text -> AST: parse one file into a :class:`~uavdsl.grammar.ast.MissionFile`.

Lark parses with the grammar of ``mission.lark`` and builds the AST nodes of
:mod:`uavdsl.grammar.ast` as it reduces each rule (callbacks in
:mod:`uavdsl.grammar.build`; no parse tree is built), giving every node the
span of the text it came from. Syntax errors become located
:class:`~uavdsl.diagnostics.Diagnostic` values (one per broken statement: the
parser recovers at the next statement), raised together as
:class:`~uavdsl.diagnostics.MissionError`; no Lark exception escapes.
"""

from __future__ import annotations

import threading

from lark import Token, UnexpectedCharacters, UnexpectedInput

from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.grammar import ast
from uavdsl.grammar.build import Description
from uavdsl.grammar.syntax import TokenProblem, mission_parser

__all__ = ["MAX_SYNTAX_ERRORS", "parse", "token_span"]

_PARSE_LOCK = threading.Lock()
"""The parser and its AST builder are shared; the builder holds the file name of one parse."""


MAX_SYNTAX_ERRORS = 20
"""Syntax errors reported for one file; past this many, the rest of the file is not read."""


def parse(text: str, path: str) -> ast.MissionFile:
    """Parse the text of one mission file; ``path`` is used in every span.

    Includes are not followed here (see :func:`uavdsl.grammar.loader.load`).
    Safe to call from several threads (parses are serialised).

    After a syntax error the parser recovers at the next statement: the
    statement with the error is set aside and the rest of the file is parsed
    on from the next line (lines keep their numbers), so that one run reports
    every syntax error, up to :data:`MAX_SYNTAX_ERRORS`.

    Raises
    ------
    MissionError
        With one diagnostic per syntax error, in the order of the text.
    """
    diagnostics: list[Diagnostic] = []
    current = text
    done_to = 0  # everything before this offset has been set aside already
    while True:
        failure = _parse_once(current, path)
        if isinstance(failure, list):
            statements = failure
            break
        error, offset = failure
        # Only a file with a syntax error needs the wording of errors.py (its
        # regular expressions and tables cost more than parsing a whole file).
        from uavdsl.grammar.errors import statement_bounds, syntax_diagnostic

        if isinstance(error, TokenProblem):
            diagnostics.append(
                Diagnostic(
                    error.code, error.message, token_span(path, error.token), help=error.help
                )
            )
        else:
            diagnostics.append(syntax_diagnostic(error, current, path))
        _, end = statement_bounds(current, offset)
        if end <= done_to or len(diagnostics) >= MAX_SYNTAX_ERRORS or end >= len(current):
            raise MissionError(diagnostics)
        # Read on after the broken statement. Everything before it has been read (and
        # only diagnostics are wanted now), so it becomes its line breaks only: lines
        # keep their numbers, and the next parse does not read it again.
        kept = current.count("\n", 0, end)
        current = "\n" * kept + current[end:]
        done_to = kept
    if diagnostics:
        raise MissionError(diagnostics)
    return ast.MissionFile(path, _attach_description(statements, path))


def _parse_once(text: str, path: str) -> list | tuple[TokenProblem | UnexpectedInput, int]:
    """The statements of ``text``, or its first syntax error and the offset it was found at."""
    parser = mission_parser()
    with _PARSE_LOCK:
        parser.options.transformer.path = path
        try:
            return parser.parse(text)
        except TokenProblem as error:
            return error, error.token.start_pos or 0
        except UnexpectedCharacters as error:
            return error, error.pos_in_stream
        except UnexpectedInput as error:
            token = getattr(error, "token", None)
            at_end = token is None or token.type == "$END"
            return error, len(text) if at_end else token.start_pos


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
