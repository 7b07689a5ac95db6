"""Mission text -> AST: parse one file into a :class:`~uavdsl.grammar.ast.MissionFile`.

Lark builds a parse tree (grammar in ``mission.lark``); :class:`_ToAst` turns it
into the frozen dataclasses of :mod:`uavdsl.grammar.ast`, giving every node the
span of the text it came from. Syntax errors become one located
:class:`~uavdsl.diagnostics.Diagnostic` (the first error in the file), raised
as :class:`~uavdsl.diagnostics.MissionError`; no Lark exception escapes.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from lark import Token, Transformer, UnexpectedInput, v_args
from lark.tree import Meta

from uavdsl.diagnostics import Diagnostic, MissionError, Span
from uavdsl.grammar import ast
from uavdsl.grammar.errors import syntax_diagnostic
from uavdsl.grammar.syntax import TokenProblem, mission_parser

__all__ = ["parse", "token_span"]


def parse(text: str, path: str) -> ast.MissionFile:
    """Parse the text of one mission file; ``path`` is used in every span.

    Includes are not followed here (see :func:`uavdsl.grammar.loader.load`).

    Raises
    ------
    MissionError
        With exactly one diagnostic: the first syntax error in the text.
    """
    try:
        tree = mission_parser().parse(text)
    except TokenProblem as problem:
        raise MissionError(
            [
                Diagnostic(
                    problem.code,
                    problem.message,
                    token_span(path, problem.token),
                    help=problem.help,
                )
            ]
        ) from None
    except UnexpectedInput as error:
        raise MissionError([syntax_diagnostic(error, text, path)]) from None
    statements = _ToAst(path).transform(tree)
    return ast.MissionFile(path, _attach_description(statements, path))


def token_span(path: str, token: Token) -> Span:
    """The span of one Lark token (Lark's columns are already 1-based, end exclusive)."""
    return Span(path, token.line, token.column, token.end_line, token.end_column)


@dataclass(frozen=True)
class _Description:
    """A description line before it is attached to the mission statement above it."""

    text: str
    span: Span


def _attach_description(statements: list, path: str) -> tuple[ast.Statement, ...]:
    """Fold a description line into the ``mission`` statement directly above it.

    The description belongs to the mission, so the AST has no statement for
    it; a description anywhere else is an error (E017).
    """
    result: list[ast.Statement] = []
    for statement in statements:
        if not isinstance(statement, _Description):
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


_ESCAPE = re.compile(r"\\([\\\"])")


def _unquote(literal: str) -> str:
    r"""The text of a string literal: ``\"`` and ``\\`` are the only escapes."""
    return _ESCAPE.sub(r"\1", literal[1:-1])


@dataclass(frozen=True)
class _Text:
    value: str
    span: Span


class _ToAst(Transformer):
    """Parse tree -> AST nodes; rule methods get the node's position in ``meta``."""

    def __init__(self, path: str):
        super().__init__(visit_tokens=True)
        self._path = path

    def _span(self, meta: Meta) -> Span:
        return Span(self._path, meta.line, meta.column, meta.end_line, meta.end_column)

    # Terminals.

    def NAME(self, token: Token) -> ast.Name:
        return ast.Name(str(token), token_span(self._path, token))

    def INT(self, token: Token) -> ast.Number:
        # The post-lexer has already refused literals too long to convert cheaply.
        return ast.Number(int(token), token_span(self._path, token))

    def STRING(self, token: Token) -> _Text:
        return _Text(_unquote(str(token)), token_span(self._path, token))

    # Keyword choices (`!rule`s keep their token).

    def range_kind(self, children: list[Token]) -> str:
        return str(children[0])

    object_kind = node_action_kind = edge_action_kind = range_kind

    # Statements.

    def start(self, children: list) -> list:
        return list(children)

    @v_args(meta=True)
    def mission_decl(self, meta: Meta, children: list) -> ast.MissionDecl:
        name, description = children
        text = description.value if description is not None else None
        return ast.MissionDecl(name, text, self._span(meta))

    @v_args(meta=True)
    def description(self, meta: Meta, children: list) -> _Description:
        return _Description(children[0].value, self._span(meta))

    @v_args(meta=True)
    def range_decl(self, meta: Meta, children: list) -> ast.RangeDecl:
        kind, value = children
        return ast.RangeDecl(kind, value, self._span(meta))

    @v_args(meta=True)
    def horizon_decl(self, meta: Meta, children: list) -> ast.HorizonDecl:
        return ast.HorizonDecl(children[0], self._span(meta))

    @v_args(meta=True)
    def object_decl(self, meta: Meta, children: list) -> ast.ObjectDecl:
        kind, name, place = children
        return ast.ObjectDecl(kind, name, place, self._span(meta))

    @v_args(meta=True)
    def lattice_decl(self, meta: Meta, children: list) -> ast.LatticeDecl:
        start, end, step = children
        return ast.LatticeDecl(start, end, step, self._span(meta))

    @v_args(meta=True)
    def uav_decl(self, meta: Meta, children: list) -> ast.UavDecl:
        name, place = children
        return ast.UavDecl(name, place, self._span(meta))

    @v_args(meta=True)
    def link_decl(self, meta: Meta, children: list) -> ast.LinkDecl:
        a, b = children
        return ast.LinkDecl(a, b, self._span(meta))

    @v_args(meta=True)
    def nofly_decl(self, meta: Meta, children: list) -> ast.NoflyDecl:
        a, b = children
        return ast.NoflyDecl(a, b, self._span(meta))

    @v_args(meta=True)
    def include_decl(self, meta: Meta, children: list) -> ast.IncludeDecl:
        return ast.IncludeDecl(children[0].value, self._span(meta))

    @v_args(meta=True)
    def optimize_decl(self, meta: Meta, children: list) -> ast.OptimizeDecl:
        return ast.OptimizeDecl(children[0], self._span(meta))

    @v_args(meta=True)
    def event_decl(self, meta: Meta, children: list) -> ast.EventDecl:
        step, (kind, subjects, places) = children
        return ast.EventDecl(step, kind, subjects, places, self._span(meta))

    # Event actions, as (kind, subjects, places) for event_decl.

    def node_action(self, children: list) -> tuple:
        kind, names = children
        return (kind, names, ())

    def divert_action(self, children: list) -> tuple:
        uav, place = children
        return ("divert", (uav,), (place,))

    def edge_action(self, children: list) -> tuple:
        kind, a, b = children
        return (kind, (), (a, b))

    # Shared pieces.

    def name_list(self, children: list) -> tuple[ast.Name, ...]:
        return tuple(children)

    @v_args(meta=True)
    def coord(self, meta: Meta, children: list) -> ast.Coord:
        x, y = children
        return ast.Coord(x, y, self._span(meta))
