"""Parser callbacks that build the AST while Lark parses (no parse tree is ever built).

The LALR parser is constructed with an instance of :class:`AstBuilder` as its
``transformer`` (see :func:`uavdsl.grammar.syntax.mission_parser`): Lark then
calls a terminal's method when it shifts that token and a rule's method when it
reduces that rule, with the rule's children (already built). That is Lark's
"tree-less" LALR mode, about twice as fast as building a tree and transforming
it afterwards, which is what a mission with 10^4 statements spends its time on.

Two consequences shape this module:

- Lark propagates positions only onto ``Tree`` results and refuses
  ``v_args(meta=True)`` for such a transformer, so every span is computed here
  from the children: a token knows its position, an AST node has its span. The
  rules whose first or last symbol is a keyword or punctuation keep their tokens
  (``!rule`` in ``mission.lark``) so that the span can start or end there, as
  the parse tree's positions did.
- The builder is shared by every parse (the parser is built once), so the file
  name that goes into the spans is set per parse in :attr:`AstBuilder.path`;
  :func:`uavdsl.grammar.parser.parse` does that under a lock.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from lark import Token

from uavdsl.diagnostics import Span
from uavdsl.grammar import ast

__all__ = ["AstBuilder", "Description", "unquote"]


@dataclass(frozen=True)
class Description:
    """A description line before it is attached to the mission statement above it."""

    text: str
    span: Span


@dataclass(frozen=True)
class _Text:
    """A string literal's text (unquoted) and the literal's span."""

    value: str
    span: Span


_ESCAPE = re.compile(r"\\([\\\"])")


def _token_span(token: Token) -> Span:
    return Span("", token.line, token.column, token.end_line, token.end_column)


def unquote(literal: str) -> str:
    r"""The text of a string literal: ``\"`` and ``\\`` are the only escapes."""
    return _ESCAPE.sub(r"\1", literal[1:-1])


class AstBuilder:
    """Lark callbacks: tokens -> names, numbers and strings; rules -> AST nodes.

    Method names are Lark's: a terminal's name (called on shift) or a rule's
    name (called on reduce with the list of its children). Keyword choices
    (``range_kind`` ...) return their token, so that the statement's span can
    start at it.
    """

    def __init__(self) -> None:
        self.path = "<text>"

    def _span(self, first: Token, last: Span) -> Span:
        """From the start of a token to the end of a child's span."""
        return Span(self.path, first.line, first.column, last.end_line, last.end_column)

    # Terminals (shifted tokens).

    def NAME(self, token: Token) -> ast.Name:
        return ast.Name(
            token.value,
            Span(self.path, token.line, token.column, token.end_line, token.end_column),
        )

    def INT(self, token: Token) -> ast.Number:
        # The post-lexer has already refused literals too long to convert cheaply.
        return ast.Number(
            int(token.value),
            Span(self.path, token.line, token.column, token.end_line, token.end_column),
        )

    def STRING(self, token: Token) -> _Text:
        return _Text(
            unquote(token.value),
            Span(self.path, token.line, token.column, token.end_line, token.end_column),
        )

    # Keyword choices (`!rule`s keep their token).

    def range_kind(self, children: list[Token]) -> Token:
        return children[0]

    object_kind = node_action_kind = edge_action_kind = range_kind
    lost_link_kind = range_kind

    # Statements.

    def start(self, children: list) -> list:
        return children

    def mission_decl(self, children: list) -> ast.MissionDecl:
        keyword, name, description = children
        if description is None:
            return ast.MissionDecl(name, None, self._span(keyword, name.span))
        return ast.MissionDecl(name, description.value, self._span(keyword, description.span))

    def description(self, children: list) -> Description:
        text = children[0]
        return Description(text.value, text.span)

    def range_decl(self, children: list) -> ast.RangeDecl:
        kind, value = children
        return ast.RangeDecl(kind.value, value, self._span(kind, value.span))

    def horizon_decl(self, children: list) -> ast.HorizonDecl:
        keyword, value = children
        return ast.HorizonDecl(value, self._span(keyword, value.span))

    def object_decl(self, children: list) -> ast.ObjectDecl:
        kind, name, _, place = children
        return ast.ObjectDecl(kind.value, name, place, self._span(kind, place.span))

    def lattice_decl(self, children: list) -> ast.LatticeDecl:
        keyword, _, start, _, end, _, step = children
        return ast.LatticeDecl(start, end, step, self._span(keyword, step.span))

    def uav_decl(self, children: list) -> ast.UavDecl:
        keyword, name, _, place = children
        return ast.UavDecl(name, place, self._span(keyword, place.span))

    def link_decl(self, children: list) -> ast.LinkDecl:
        keyword, a, _, b = children
        return ast.LinkDecl(a, b, self._span(keyword, b.span))

    def nofly_decl(self, children: list) -> ast.NoflyDecl:
        keyword, a, _, b = children
        return ast.NoflyDecl(a, b, self._span(keyword, b.span))

    def include_decl(self, children: list) -> ast.IncludeDecl:
        keyword, path = children
        return ast.IncludeDecl(path.value, self._span(keyword, path.span))

    def optimize_decl(self, children: list) -> ast.OptimizeDecl:
        keyword, names = children
        return ast.OptimizeDecl(names, self._span(keyword, names[-1].span))

    def event_decl(self, children: list) -> ast.EventDecl:
        keyword, _, step, _, (kind, subjects, places) = children
        last = places[-1] if places else subjects[-1]
        return ast.EventDecl(step, kind, subjects, places, self._span(keyword, last.span))

    def lost_link_decl(self, children: list) -> ast.LostLinkDecl:
        keyword, _, kind = children
        end = Span(self.path, kind.line, kind.column, kind.end_line, kind.end_column)
        return ast.LostLinkDecl(kind.value, self._span(keyword, end))

    def share_plans_decl(self, children: list) -> ast.SharePlansDecl:
        keyword, plans = children
        return ast.SharePlansDecl(self._span(keyword, _token_span(plans)))

    # Event actions, as (kind, subjects, places) for event_decl.

    def node_action(self, children: list) -> tuple:
        kind, names = children
        return (kind.value, names, ())

    def divert_action(self, children: list) -> tuple:
        uav, place = children
        return ("divert", (uav,), (place,))

    def edge_action(self, children: list) -> tuple:
        kind, a, b = children
        return (kind.value, (), (a, b))

    # Geo-reference statements (docs/export.md).

    def origin_decl(self, children: list) -> ast.OriginDecl:
        keyword, latitude, _, longitude = children
        return ast.OriginDecl(latitude, longitude, self._span(keyword, longitude.span))

    def cell_decl(self, children: list) -> ast.CellDecl:
        keyword, size, unit = children
        return ast.CellDecl(size, unit, self._span(keyword, (unit or size).span))

    def altitude_decl(self, children: list) -> ast.AltitudeDecl:
        keyword, height, unit = children
        return ast.AltitudeDecl(height, unit, self._span(keyword, (unit or height).span))

    def step_duration_decl(self, children: list) -> ast.StepDurationDecl:
        keyword, _, seconds, unit = children
        return ast.StepDurationDecl(seconds, unit, self._span(keyword, (unit or seconds).span))

    def decimal(self, children: list) -> ast.Real:
        whole, fraction = children
        if fraction is None:
            return ast.Real(float(whole.value), str(whole.value), whole.span)
        # The post-lexer has put the whole literal (`-0.5`) into the FRACTION token.
        s = whole.span
        return ast.Real(
            float(fraction.value),
            fraction.value,
            Span(self.path, s.line, s.column, fraction.end_line, fraction.end_column),
        )

    # The unreliable network (docs/network.md).

    def bandwidth_decl(self, children: list) -> ast.BandwidthDecl:
        keyword, _, value = children
        return ast.BandwidthDecl(value, self._span(keyword, value.span))

    def loss_decl(self, children: list) -> ast.LossDecl:
        keyword, _, near, _, far = children
        return ast.LossDecl(near, far, self._span(keyword, far.span))

    def priority_decl(self, children: list) -> ast.PriorityDecl:
        keyword, _, name = children
        return ast.PriorityDecl(name, self._span(keyword, name.span))

    def priority_name(self, children: list) -> ast.Name:
        (word,) = children
        return word if isinstance(word, ast.Name) else self.NAME(word)

    def picture_decl(self, children: list) -> ast.PictureSizeDecl:
        keyword, _, value = children
        return ast.PictureSizeDecl(value, self._span(keyword, value.span))

    def traffic_decl(self, children: list) -> ast.TrafficDecl:
        keyword, source, _, destination, _, rate, window = children
        start, end = window if window is not None else (None, None)
        last = end.span if end is not None else rate.span
        return ast.TrafficDecl(source, destination, rate, start, end, self._span(keyword, last))

    def traffic_window(self, children: list) -> tuple[ast.Number, ast.Number]:
        _, _, start, _, _, end = children
        return (start, end)

    def percent(self, children: list) -> ast.Percent:
        number, sign = children
        sign_span = _token_span(sign)
        first = number.span
        spaced = (first.end_line, first.end_column) != (sign_span.line, sign_span.column)
        return ast.Percent(
            number,
            spaced,
            Span(self.path, first.line, first.column, sign.end_line, sign.end_column),
        )

    # Shared pieces.

    def name_list(self, children: list) -> tuple[ast.Name, ...]:
        return tuple(children)

    def coord(self, children: list) -> ast.Coord:
        left, x, _, y, right = children
        return ast.Coord(
            x, y, Span(self.path, left.line, left.column, right.end_line, right.end_column)
        )
