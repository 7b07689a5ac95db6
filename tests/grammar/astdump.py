"""A compact, readable text form of parsed statements, for golden files.

One line per statement: the node type with its span, then its fields. Spans
are written ``line:col-endcol`` when the node is on one line, else
``line:col-endline:endcol``; names and numbers are ``value@span``.

    >>> dump_statements(parse("uav u1 at hb", "f").statements)
    'UavDecl@1:1-13 name=u1@1:5-7 at=hb@1:11-13'
"""

from __future__ import annotations

import dataclasses

from uavdsl.diagnostics import Span
from uavdsl.grammar import ast

__all__ = ["dump_statements", "dump_node", "span_text"]


def span_text(span: Span) -> str:
    if span.line == span.end_line:
        return f"{span.line}:{span.column}-{span.end_column}"
    return f"{span.line}:{span.column}-{span.end_line}:{span.end_column}"


def dump_node(value: object) -> str:
    if isinstance(value, ast.Name):
        return f"{value.value}@{span_text(value.span)}"
    if isinstance(value, ast.Number):
        return f"{value.value}@{span_text(value.span)}"
    if isinstance(value, ast.Real):
        return f"{value.text}@{span_text(value.span)}"
    if isinstance(value, ast.Coord):
        return f"({dump_node(value.x)}, {dump_node(value.y)})@{span_text(value.span)}"
    if isinstance(value, tuple):
        return "[" + ", ".join(dump_node(item) for item in value) + "]"
    if dataclasses.is_dataclass(value):
        fields = [
            f"{f.name}={dump_node(getattr(value, f.name))}"
            for f in dataclasses.fields(value)
            if f.name != "span"
        ]
        head = f"{type(value).__name__}@{span_text(value.span)}"
        return " ".join([head, *fields])
    return repr(value)


def dump_statements(statements: tuple[ast.Statement, ...]) -> str:
    return "\n".join(dump_node(statement) for statement in statements)
