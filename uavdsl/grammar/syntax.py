"""The loaded mission grammar: the Lark parser, its post-lexer and the keyword table.

The grammar text lives in ``mission.lark`` (package data); Lark's LALR(1)
analysis of it ships beside it as ``mission.tables``
(:mod:`uavdsl.grammar.tables`), from which :func:`mission_parser` loads the
parser once per process (it is cached). The parser runs in tree-less mode:
the AST is built by the callbacks of :mod:`uavdsl.grammar.build` during the
parse. Its lexer is
:class:`~uavdsl.grammar.lexer.MissionLexer`, an equivalent of Lark's contextual
lexer that takes about half its time per token. The post-lexer is where the
language's line structure and lexical limits live, because they concern the
token stream rather than the tree:

- a newline inside ``( )`` or right after a comma continues the statement;
- blank lines and comment-only lines collapse into one statement separator;
- a NAME spelled like a keyword becomes that keyword's token, so a keyword
  used as a name is a syntax error in every parser state (the contextual lexer
  alone would happily read ``relay`` as a name after ``base``);
- integer literals longer than ``MAX_INT_DIGITS`` digits and names longer than
  ``MAX_NAME_LENGTH`` characters are refused before anything converts them.

Problems found here are raised as :class:`TokenProblem`, in source order,
interleaved with the parser's own errors, so "the first syntax error" is
really the first one in the file.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterator

from lark import Lark, Token
from lark.lark import PostLex
from lark.lexer import Lexer

from uavdsl import limits
from uavdsl.grammar.build import AstBuilder
from uavdsl.grammar.lexer import MissionLexer
from uavdsl.grammar.tables import grammar_text, load_parser

__all__ = [
    "KEYWORDS",
    "STATEMENT_KEYWORDS",
    "EVENT_KEYWORDS",
    "NAME_PATTERN",
    "TokenProblem",
    "mission_parser",
    "build_parser",
    "keyword_terminals",
]

NAME_PATTERN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
"""The spelling of a name (docs/language.md); keywords share it but are not names."""

STATEMENT_KEYWORDS = (
    "mission",
    "radio",
    "move",
    "sensing",
    "horizon",
    "base",
    "relay",
    "target",
    "waypoint",
    "waypoints",
    "uav",
    "link",
    "nofly",
    "include",
    "optimize",
    "at",
    "origin",
    "cell",
    "altitude",
    "step",
    "network",
    "picture",
    "traffic",
    "lost",
    "share",
)
"""The words that can start a statement, used to suggest a fix for an unknown one."""

EVENT_KEYWORDS = ("fail", "repair", "abort", "lose", "divert", "block", "unblock")
"""The words that can follow ``at step N:``."""


class TokenProblem(Exception):
    """A lexical problem found by the post-lexer; the parser turns it into a Diagnostic."""

    def __init__(self, code: str, message: str, token: Token, help: str | None = None):
        super().__init__(message)
        self.code = code
        self.message = message
        self.token = token
        self.help = help


class _LinePostLexer(PostLex):
    """Applies the line rules and the lexical limits to the token stream (see module doc)."""

    # The contextual lexer only tries the terminals of the current parser state.
    # Newlines must always be seen (to be dropped inside parentheses), and NAME
    # must always compete so that `linkw1` is read as one word, never as the
    # keyword `link` followed by the name `w1`.
    always_accept = ("_NL", "NAME")

    def __init__(self) -> None:
        self.keywords: dict[str, str] = {}

    def process(self, stream: Iterator[Token]) -> Iterator[Token]:
        # The hot loop of the front end (one pass per token): names bound locally,
        # the common token kinds tested first, no allocation unless a word is a
        # keyword spelled where only a name was lexed.
        keywords = self.keywords
        max_name, max_digits = limits.MAX_NAME_LENGTH, limits.MAX_INT_DIGITS
        depth = 0
        previous = ""  # the type of the last token passed on ("" before the first)
        last: Token | None = None  # that token
        for token in stream:
            kind = token.type
            if kind == "NAME":
                keyword = keywords.get(token.value)
                if keyword is not None:
                    token = Token.new_borrow_pos(keyword, token.value, token)
                    kind = keyword
                elif len(token.value) > max_name:
                    _name_too_long(token)
            elif kind == "_NL":
                if depth or previous in ("", "COMMA", "_NL"):
                    continue
            elif kind == "LPAR":
                depth += 1
            elif kind == "RPAR":
                if depth:
                    depth -= 1
            elif kind == "INT" and len(token.value) > max_digits:
                _check_int(token)
            elif kind == "FRACTION":
                token = _decimal(last, token)
            previous, last = kind, token
            yield token


def _name_too_long(token: Token) -> None:
    raise TokenProblem(
        "E006",
        f"name is {len(token.value)} characters long; the limit is {limits.MAX_NAME_LENGTH}",
        token,
        help="choose a shorter name",
    )


def _check_int(token: Token) -> None:
    digits = len(token.value.lstrip("-"))
    if digits > limits.MAX_INT_DIGITS:
        raise TokenProblem(
            "E005",
            f"number has {digits} digits; the limit is {limits.MAX_INT_DIGITS}",
            token,
            help="mission numbers are grid units, steps and ranges; none needs this many digits",
        )


def _decimal(whole: Token | None, fraction: Token) -> Token:
    """``47`` then ``.397742`` -> one FRACTION token holding the literal ``47.397742``.

    The grammar accepts a FRACTION only right after an INT; written apart
    (``47 .39``) it is refused here, so a decimal number is one word.
    """
    if whole is None or whole.type != "INT" or whole.end_pos != fraction.start_pos:
        raise TokenProblem(
            "E010",
            f"a decimal number is written without spaces, not `... {fraction.value}`",
            fraction,
            help="write it in one piece, such as `47.397742`",
        )
    digits = len(fraction.value) - 1
    if digits > limits.MAX_INT_DIGITS:
        raise TokenProblem(
            "E005",
            f"number has {digits} digits after the point; the limit is {limits.MAX_INT_DIGITS}",
            fraction,
            help="coordinates need at most 7 decimals (about 1 cm)",
        )
    return Token.new_borrow_pos("FRACTION", whole.value + fraction.value, fraction)


def keyword_terminals(parser: Lark) -> dict[str, str]:
    """Map every keyword of the grammar (a quoted word) to its terminal name."""
    table: dict[str, str] = {}
    for terminal in parser.terminals:
        pattern = terminal.pattern
        if pattern.type == "str" and NAME_PATTERN.fullmatch(pattern.value):
            table[pattern.value] = terminal.name
    return table


@functools.cache
def mission_parser() -> Lark:
    """The compiled LALR parser (loaded on first use, then shared).

    It is loaded from the tables shipped with the package
    (:mod:`uavdsl.grammar.tables`), or built from the grammar when they do not
    match it.

    Its ``parse`` returns the statements (AST nodes, a description line still
    as :class:`~uavdsl.grammar.build.Description`), not a tree; the file name
    in their spans is ``parser.options.transformer.path``. Use
    :func:`uavdsl.grammar.parser.parse`, which sets it.
    """
    text = grammar_text()
    postlex = _LinePostLexer()
    parser = load_parser(text, MissionLexer, postlex, AstBuilder())
    if parser is None:  # tables older than the grammar or another Lark: build them
        return build_parser()
    postlex.keywords = keyword_terminals(parser)
    return parser


def build_parser(lexer: str | type[Lexer] = MissionLexer) -> Lark:
    """A new parser built from the mission grammar (slow: use the cached :func:`mission_parser`).

    ``lexer="contextual"`` builds the same parser on Lark's own contextual
    lexer, the reference :class:`~uavdsl.grammar.lexer.MissionLexer` is tested
    against.
    """
    text = grammar_text()
    postlex = _LinePostLexer()
    parser = Lark(
        text,
        parser="lalr",
        lexer=lexer,
        postlex=postlex,
        # Tree-less mode: the AST is built during the parse (see build.py). Lark
        # would only propagate positions onto Tree results, so it is not asked to.
        transformer=AstBuilder(),
        propagate_positions=False,
        maybe_placeholders=True,
    )
    postlex.keywords = keyword_terminals(parser)
    return parser


def _keywords() -> frozenset[str]:
    return frozenset(keyword_terminals(mission_parser()))


KEYWORDS: frozenset[str] = _keywords()
"""Every reserved word of the language (docs/language.md: keywords are not names)."""
