"""Safe, reversible mapping between mission names / locations and ASP terms.

Every value that comes from a mission file reaches the ASP program only through
this module, so nothing in a mission file can become ASP code:

* a name that is a plain ASP constant (``[a-z][A-Za-z0-9_]*``, not the
  keyword ``not`` and not one of the constants the program itself defines,
  :data:`RESERVED_CONSTANTS`) becomes that constant, which keeps the facts
  readable (``uav(u1).``);
* any other legal name (``U1``, ``_x``, ``not``, ``imax``) becomes an ASP string
  (``uav("U1").``). Mission names match ``[A-Za-z_][A-Za-z0-9_]*``, so a
  string never needs escaping; the clingo API escapes it anyway.
* a location ``(x, y)`` becomes the tuple term ``(x,y)``.

Because a name maps to a string only when it is *not* a legal constant, no two
names map to the same term. Answer-set symbols are read back with the clingo
:class:`~clingo.Symbol` API (never by slicing their text).

    >>> str(name_term("u1")), str(name_term("U1")), str(name_term("not"))
    ('u1', '"U1"', '"not"')
    >>> str(name_term("imax"))
    '"imax"'
    >>> symbol_name(name_term("U1"))
    'U1'
    >>> symbol_point(point_term((3, -4)))
    (3, -4)
"""

from __future__ import annotations

import re

import clingo

from uavdsl.model import Point

__all__ = [
    "ASP_KEYWORDS",
    "RESERVED_CONSTANTS",
    "TermError",
    "name_term",
    "point_term",
    "symbol_name",
    "symbol_point",
    "symbol_int",
]

ASP_KEYWORDS = frozenset({"not"})
"""Lowercase words that the gringo lexer does not read as constants."""

RESERVED_CONSTANTS = frozenset({"imax", "imin", "istop"})
"""Constants that a compiled program or clingo's ``<incmode>`` library defines with
``#const``: ``#const imax=51.`` would turn a fact ``target(imax).`` into
``target(51).``, so a mission name spelled like one of them becomes a string.
Any ``#const`` the compiler emits must be listed here."""

_CONSTANT = re.compile(r"[a-z][A-Za-z0-9_]*")
_NOT_CONSTANTS = ASP_KEYWORDS | RESERVED_CONSTANTS


class TermError(ValueError):
    """A symbol that is not the term of a name, a location or an integer."""


def name_term(name: str) -> clingo.Symbol:
    """The ASP term of a mission name: a constant when that is legal, else a string."""
    if _CONSTANT.fullmatch(name) and name not in _NOT_CONSTANTS:
        return clingo.Function(name)
    return clingo.String(name)


def point_term(p: Point) -> clingo.Symbol:
    """The ASP term of a location: the tuple ``(x,y)``."""
    return clingo.Tuple_((clingo.Number(p[0]), clingo.Number(p[1])))


def symbol_name(sym: clingo.Symbol) -> str:
    """The mission name of a term made by :func:`name_term`."""
    if sym.type is clingo.SymbolType.String:
        return sym.string
    if sym.type is clingo.SymbolType.Function and sym.name and not sym.arguments:
        return sym.name
    raise TermError(f"not the term of a name: {sym}")


def symbol_point(sym: clingo.Symbol) -> Point:
    """The location of a term made by :func:`point_term`."""
    if (
        sym.type is clingo.SymbolType.Function
        and sym.name == ""
        and len(sym.arguments) == 2
        and all(a.type is clingo.SymbolType.Number for a in sym.arguments)
    ):
        return (sym.arguments[0].number, sym.arguments[1].number)
    raise TermError(f"not the term of a location: {sym}")


def symbol_int(sym: clingo.Symbol) -> int:
    """The integer of a number term (a step)."""
    if sym.type is clingo.SymbolType.Number:
        return sym.number
    raise TermError(f"not an integer: {sym}")
