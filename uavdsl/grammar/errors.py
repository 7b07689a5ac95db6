"""Friendly syntax errors: a Lark exception -> one Diagnostic in words a user understands.

Two layers, tried in order:

1. **By example.** :data:`EXAMPLES` lists typical mistakes ("a missing comma
   looks like this"). Lark's :meth:`UnexpectedInput.match_examples` finds the
   example that fails in the same parser state as the user's text, and its
   label picks the message and the help line.
2. **By expectation.** Otherwise the message is built from the token found and
   the set of tokens the parser would have accepted, translated to words
   ("expected a number", "expected `at`"), never Lark's terminal names.

Before both, two situations are recognised from the text itself because the
parser notices them late: an unclosed ``(`` (the error shows up on a later
line, so a note points back at the parenthesis) and an unterminated string.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from lark import Token, UnexpectedCharacters, UnexpectedInput

from uavdsl.diagnostics import Diagnostic, Span
from uavdsl.grammar.syntax import EVENT_KEYWORDS, KEYWORDS, STATEMENT_KEYWORDS, mission_parser

__all__ = ["syntax_diagnostic", "statement_bounds", "EXAMPLES", "SYNTAX_TEMPLATES"]

SYNTAX_TEMPLATES: dict[str, str] = {
    "mission": "mission NAME",
    "radio": "radio range N",
    "move": "move range N",
    "sensing": "sensing range N",
    "horizon": "horizon N",
    "base": "base NAME at PLACE",
    "relay": "relay NAME at PLACE",
    "target": "target NAME at PLACE",
    "waypoint": "waypoint NAME at PLACE",
    "waypoints": "waypoints from (X0, Y0) to (X1, Y1) step S",
    "uav": "uav NAME at PLACE",
    "link": "link PLACE -- PLACE",
    "nofly": "nofly PLACE -- PLACE",
    "include": 'include "PATH.mission"',
    "optimize": "optimize length, staleness",
    "at": "at step N: EVENT",
    "fail": "at step N: fail NAME, ...",
    "repair": "at step N: repair NAME, ...",
    "abort": "at step N: abort UAV, ...",
    "lose": "at step N: lose UAV, ...",
    "divert": "at step N: divert UAV to PLACE",
    "block": "at step N: block PLACE -- PLACE",
    "unblock": "at step N: unblock PLACE -- PLACE",
    "origin": "origin LAT, LON",
    "cell": "cell N m",
    "altitude": "altitude N m",
    "step": "step duration N s",
    "network": "network bandwidth N | network loss A% to B% | network priority mission|fifo",
    "picture": "picture size N",
    "traffic": "traffic NAME -> NAME rate N [from step N to step M]",
    "lost": "lost link return|hold",
    "share": "share plans",
}
"""The shape of each statement, by its first word (events: by their action word)."""

_STATEMENT_HELP = "a statement starts with one of: " + ", ".join(
    f"`{word}`" for word in STATEMENT_KEYWORDS
)
_EVENT_HELP = "events are written `at step N: ACTION`, e.g. `at step 6: fail r1, r2`"

# The contexts in which a place may appear, with a hole `{}` where the place goes.
_PLACE_CONTEXTS = (
    "base b at {}",
    "uav u at {}",
    "link {} -- a",
    "link a -- {}",
    "nofly {} -- a",
    "nofly a -- {}",
    "at step 1: divert u to {}",
    "at step 1: block {} -- a",
    "at step 1: block a -- {}",
    "at step 1: unblock {} -- a",
    "at step 1: unblock a -- {}",
)
_COORD_CONTEXTS = (
    *_PLACE_CONTEXTS,
    "waypoints from {} to (1, 1) step 1",
    "waypoints from (0, 0) to {} step 1",
)
_PAIR_STATEMENTS = ("link", "nofly", "at step 1: block", "at step 1: unblock")

EXAMPLES: dict[str, tuple[str, ...]] = {
    "comma-in-coordinate": tuple(context.format("(0 0)") for context in _COORD_CONTEXTS),
    "comma-in-list": ("at step 1: fail a b", "optimize length staleness"),
    "missing-at": ("base b (0, 0)", "base b c", "uav u (0, 0)", "uav u b"),
    "missing-step-keyword": ("at 1: fail a",),
    "missing-step-number": ("at step: fail a",),
    "missing-colon": ("at step 1 fail a",),
    "unknown-event": ("at step 1: explode a",),
    "missing-to": ("at step 1: divert u (0, 0)", "at step 1: divert u b"),
    "missing-dashes": tuple(
        f"{head} {a} {b}" for head in _PAIR_STATEMENTS for a in ("a", "(0, 0)") for b in ("b",)
    ),
    "missing-range": ("radio 7", "move 3", "sensing 3"),
    "lattice-shape": (
        "waypoints (0, 0) to (1, 1) step 1",
        "waypoints from (0, 0) (1, 1) step 1",
        "waypoints from (0, 0) to (1, 1) 1",
        "waypoints from (0, 0) to (1, 1)",
    ),
    "unquoted-include": ("include common.mission", "include common"),
}
"""Typical mistakes by label; each is matched at the start of a file and after a statement."""


def syntax_diagnostic(error: UnexpectedInput, text: str, path: str) -> Diagnostic:
    """Describe a Lark parse error as one located, friendly Diagnostic."""
    if isinstance(error, UnexpectedCharacters):
        return _unexpected_character(error, text, path)
    token: Token = error.token
    at_end = token.type == "$END"
    context = _scan(text, len(text) if at_end else token.start_pos)
    found = _Found.of(token, at_end, context)
    if (diagnostic := _unclosed_parenthesis(found, context, path)) is not None:
        return diagnostic
    if found.type == "FRACTION":
        return _decimal_not_allowed(found, context, path)
    expected = _expected_terminals(error)
    label = _match_example(error, expected)
    if label is not None:
        return _BY_LABEL[label](found, expected, context, path)
    return _by_expectation(found, expected, context, path)


def _match_example(error: UnexpectedInput, expected: frozenset[str]) -> str | None:
    """The label of the typical mistake that fails like ``error`` does, if any.

    Lark compares parser states by their top and depth only, and LALR shares
    states between contexts (the state after a coordinate's `)` is the same in
    a `link` and in a `waypoints` statement), so the examples are first narrowed
    to those whose accepted tokens are the same. Lark's own ``use_accepts``
    would do that too, but Lark 1.3 crashes while logging a mismatch for
    errors raised by the contextual lexer.
    """
    candidates = [
        (label, [text for text in texts if _example_expected(text) == expected])
        for label, texts in _EXAMPLE_PAIRS
    ]
    candidates = [(label, texts) for label, texts in candidates if texts]
    if not candidates:
        return None
    return error.match_examples(_example_parse, candidates, use_accepts=False)


# --------------------------------------------------------------------------- context


@dataclass(frozen=True)
class _Scanned:
    """What the text says before the error position (comments and strings skipped)."""

    open_parens: tuple[tuple[int, int], ...]  # (line, column) of each unclosed `(`
    previous: tuple[str, int, int, int] | None  # (text, line, column, end column)
    statement_word: str | None  # the first word of the statement being parsed
    event_word: str | None = None  # the action word of an `at step N: ACTION` statement


_LEXEME = re.compile(
    r"""(?P<comment>\#[^\r\n]*)
      | (?P<string>"(?:[^"\\\r\n]|\\[^\r\n])*"?)
      | (?P<newline>\r?\n)
      | (?P<space>[\t\f \r]+)
      | (?P<word>[A-Za-z0-9_]+|--)
      | (?P<other>.)""",
    re.VERBOSE,
)


def _scan(text: str, offset: int) -> _Scanned:
    """Re-read the text up to ``offset`` with the language's line rules (cheap, linear)."""
    parens: list[tuple[int, int]] = []
    previous: tuple[str, int, int, int] | None = None
    statement_word: str | None = None
    lexemes: list[str] = []
    line, line_start = 1, 0
    for match in _LEXEME.finditer(text, 0, offset):
        kind, lexeme, start = match.lastgroup, match.group(), match.start()
        if kind == "newline":
            continues = parens or (previous is not None and previous[0] == ",")
            if not continues:
                statement_word = None
                lexemes = []
            line, line_start = line + 1, match.end()
            continue
        if kind in ("comment", "space"):
            continue
        column = start - line_start + 1
        if statement_word is None:
            statement_word = lexeme
        if len(lexemes) < 5:
            lexemes.append(lexeme)
        if lexeme == "(":
            parens.append((line, column))
        elif lexeme == ")" and parens:
            parens.pop()
        previous = (lexeme, line, column, column + len(lexeme))
    event_word = lexemes[4] if statement_word == "at" and len(lexemes) == 5 else None
    return _Scanned(tuple(parens), previous, statement_word, event_word)


def statement_bounds(text: str, offset: int) -> tuple[int, int]:
    """Where the statement around ``offset`` starts, and the end of the line of ``offset``.

    A statement continues on the next line inside ``( )`` and after a comma, as
    the parser reads it. The end is the offset of the line break after
    ``offset`` (or the end of the text): the parser recovers from a syntax error
    by setting this part aside and reading on from the next line.
    """
    start, parens, previous = 0, 0, ""
    fresh = True  # the next lexeme starts a statement
    for match in _LEXEME.finditer(text, 0, offset):
        kind, lexeme = match.lastgroup, match.group()
        if kind == "newline":
            if not parens and previous != ",":
                fresh = True
            continue
        if kind in ("comment", "space"):
            continue
        if fresh:
            start, parens, fresh = match.start(), 0, False
        if lexeme == "(":
            parens += 1
        elif lexeme == ")" and parens:
            parens -= 1
        previous = lexeme
    if fresh:  # the error is on a line of its own (a stray token after a line break)
        start = text.rfind("\n", 0, offset) + 1
    end = text.find("\n", offset)
    return start, len(text) if end < 0 else end


@dataclass(frozen=True)
class _Found:
    """The token the parser stopped at, with its position and description."""

    type: str
    value: str
    line: int
    column: int
    end_line: int
    end_column: int
    first_on_line: bool

    @classmethod
    def of(cls, token: Token, at_end: bool, context: _Scanned) -> _Found:
        if at_end and context.previous is not None:
            _, line, _, end = context.previous
            position = (line, end, line, end)
        elif at_end:
            position = (1, 1, 1, 1)
        elif token.type == "_NL":  # point at the end of the line, not across the line break
            position = (token.line, token.column, token.line, token.column)
        else:
            position = (token.line, token.column, token.end_line, token.end_column)
        first = context.previous is None or context.previous[1] < position[0]
        return cls(token.type, str(token), *position, first)

    def span(self, path: str) -> Span:
        return Span(path, self.line, self.column, self.end_line, self.end_column)

    @property
    def is_keyword(self) -> bool:
        return self.value in KEYWORDS and self.type not in ("NAME", "STRING")

    def describe(self) -> str:
        if self.type == "$END":
            return "the end of the file"
        if self.type == "_NL":
            return "the end of the line"
        if self.type == "NAME":
            return f"name `{self.value}`"
        if self.type == "INT":
            return f"number `{self.value}`"
        if self.type == "STRING":
            shown = self.value if len(self.value) <= 30 else self.value[:27] + '..."'
            return f"string `{shown}`"
        if self.is_keyword:
            return f"keyword `{self.value}`"
        return f"`{self.value}`"


def _expected_terminals(error: UnexpectedInput) -> frozenset[str]:
    """The terminals the parser would really accept here.

    Lark's ``accepts`` simulates each token on a copy of the parser; its
    ``expected`` may include lexer-only terminals or LALR look-aheads that a
    shared state carries for other contexts.
    """
    accepts = getattr(error, "accepts", None)
    if accepts:
        return frozenset(accepts)
    state = error.state  # pragma: no cover - LALR errors always carry an interactive parser
    return frozenset(name for name in state.parse_conf.states[state.position] if name.isupper())


# --------------------------------------------------------------------------- describing


def _terminal_words() -> dict[str, str]:
    words = {
        "NAME": "a name",
        "INT": "a number",
        "STRING": 'a quoted string "..."',
        "_NL": "the end of the line",
        "$END": "the end of the line",
    }
    for terminal in mission_parser().terminals:
        if terminal.pattern.type == "str":
            words.setdefault(terminal.name, f"`{terminal.pattern.value}`")
    return words


_TERMINAL_WORDS = _terminal_words()
_KEYWORD_TERMINALS = {
    t.pattern.value: t.name for t in mission_parser().terminals if t.pattern.type == "str"
}
_STATEMENT_TERMINALS = frozenset(_KEYWORD_TERMINALS[word] for word in STATEMENT_KEYWORDS)
_EVENT_TERMINALS = frozenset(_KEYWORD_TERMINALS[word] for word in EVENT_KEYWORDS)
_FIRST, _LAST = ("NAME", "LPAR", "INT", "STRING"), ("_NL", "$END")
_TERMINAL_ORDER = [
    *_FIRST,
    *sorted(set(_TERMINAL_WORDS) - set(_FIRST) - set(_LAST)),
    *_LAST,
]


def _describe_expected(expected: frozenset[str]) -> str:
    """Translate a set of terminals into a phrase: "a name or a coordinate (X, Y)"."""
    if expected & _STATEMENT_TERMINALS and len(expected & _STATEMENT_TERMINALS) > 3:
        return "a statement"
    if expected >= _EVENT_TERMINALS:
        return "an event (" + ", ".join(f"`{word}`" for word in EVENT_KEYWORDS) + ")"
    if {"NAME", "LPAR"} <= expected:
        phrases = ["a name or a coordinate `(X, Y)`"]
        expected = expected - {"NAME", "LPAR"}
    else:
        phrases = []
    seen: set[str] = set(phrases)
    for name in sorted(expected, key=_order):
        phrase = _TERMINAL_WORDS.get(name, name)
        if phrase not in seen:
            seen.add(phrase)
            phrases.append(phrase)
    if not phrases:  # pragma: no cover - a parser state always accepts something
        return "something else"
    if len(phrases) == 1:
        return phrases[0]
    return ", ".join(phrases[:-1]) + " or " + phrases[-1]


def _order(name: str) -> tuple[int, str]:
    try:
        return (_TERMINAL_ORDER.index(name), name)
    except ValueError:  # pragma: no cover - every terminal is in the order list
        return (len(_TERMINAL_ORDER), name)


def _template_help(context: _Scanned) -> str | None:
    word = context.event_word if context.event_word in EVENT_KEYWORDS else context.statement_word
    template = SYNTAX_TEMPLATES.get(word or "")
    return f"the statement is written `{template}`" if template else None


def _diagnostic(
    code: str, message: str, found: _Found, path: str, help: str | None = None
) -> Diagnostic:
    return Diagnostic(code, message, found.span(path), help=help)


# --------------------------------------------------------------------------- by example


def _example_error(text: str) -> UnexpectedInput:
    """The error an example raises; memoised because the examples never change."""
    cached = _EXAMPLE_ERRORS.get(text)
    if cached is None:
        try:
            mission_parser().parse(text)
        except UnexpectedInput as error:
            cached = error
        else:  # pragma: no cover - guarded by a test that every example fails
            raise AssertionError(f"example parses without error: {text!r}")
        _EXAMPLE_ERRORS[text] = cached
        _EXAMPLE_EXPECTED[text] = _expected_terminals(cached)
    return cached


def _example_expected(text: str) -> frozenset[str]:
    _example_error(text)
    return _EXAMPLE_EXPECTED[text]


def _example_parse(text: str) -> None:
    """The parse function given to ``match_examples``: re-raises the memoised error."""
    raise _example_error(text).with_traceback(None)


_EXAMPLE_ERRORS: dict[str, UnexpectedInput] = {}
_EXAMPLE_EXPECTED: dict[str, frozenset[str]] = {}

# Each example twice: as the first statement and after one, because Lark compares
# the whole parser state and the state stack is one deeper after a statement.
_EXAMPLE_PAIRS: tuple[tuple[str, tuple[str, ...]], ...] = tuple(
    (label, tuple(variant for text in texts for variant in (text, "mission m\n" + text)))
    for label, texts in EXAMPLES.items()
)

_Builder = Callable[[_Found, frozenset[str], _Scanned, str], Diagnostic]


def _decimal_not_allowed(found: _Found, context: _Scanned, path: str) -> Diagnostic:
    """A decimal number where the language wants an integer (all but the geo statements)."""
    whole = context.previous[0] if context.previous else ""
    return _diagnostic(
        "E010",
        f"expected a whole number, found the decimal `{whole}{found.value}`",
        found,
        path,
        help="only `origin`, `cell`, `altitude` and `step duration` take decimals; "
        "grid coordinates, ranges and steps are integers",
    )


def _missing_comma(found: _Found, expected: frozenset[str], context: _Scanned, path: str):
    if context.statement_word == "origin":
        return _diagnostic(
            "E012",
            f"expected `,` between the latitude and the longitude, found {found.describe()}",
            found,
            path,
            help="the statement is written `origin LAT, LON`, e.g. `origin 47.397742, 8.545594`",
        )
    in_coordinate = bool(context.open_parens)
    if in_coordinate:
        return _diagnostic(
            "E012",
            f"expected `,` between the two numbers of a coordinate, found {found.describe()}",
            found,
            path,
            help="a coordinate is written `(X, Y)`",
        )
    return _diagnostic(
        "E012",
        f"expected `,` between the names, found {found.describe()}",
        found,
        path,
        help="separate the names of a list with commas: `a, b, c`",
    )


def _missing_at(found: _Found, expected: frozenset[str], context: _Scanned, path: str):
    return _diagnostic(
        "E013",
        f"expected `at` before the place, found {found.describe()}",
        found,
        path,
        help=_template_help(context),
    )


def _bad_event(message: str, help: str = _EVENT_HELP) -> _Builder:
    def build(found: _Found, expected: frozenset[str], context: _Scanned, path: str):
        return _diagnostic("E016", message.format(found=found.describe()), found, path, help)

    return build


def _unknown_event(found: _Found, expected: frozenset[str], context: _Scanned, path: str):
    if found.type == "NAME":
        guess = _closest(found.value, EVENT_KEYWORDS)
        message = f"unknown event `{found.value}`" + (f"; did you mean `{guess}`?" if guess else "")
    else:
        message = f"expected an event after `:`, found {found.describe()}"
    help = "an event is one of " + ", ".join(f"`{word}`" for word in EVENT_KEYWORDS)
    return _diagnostic("E016", message, found, path, help)


def _shaped(help: str | None = None) -> _Builder:
    """A general syntax error with the expected tokens and the statement's shape as help."""

    def build(found: _Found, expected: frozenset[str], context: _Scanned, path: str):
        message = f"expected {_describe_expected(expected)}, found {found.describe()}"
        return _diagnostic("E010", message, found, path, help or _template_help(context))

    return build


_BY_LABEL: dict[str, _Builder] = {
    "comma-in-coordinate": _missing_comma,
    "comma-in-list": _missing_comma,
    "missing-at": _missing_at,
    "missing-step-keyword": _bad_event("expected `step` after `at`, found {found}"),
    "missing-step-number": _bad_event("expected the step number after `step`, found {found}"),
    "missing-colon": _bad_event("expected `:` after the step number, found {found}"),
    "unknown-event": _unknown_event,
    "missing-to": _bad_event(
        "expected `to` before the destination of `divert`, found {found}",
        help="write `at step N: divert UAV to PLACE`",
    ),
    "missing-dashes": _shaped("a pair of places is joined with `--`, e.g. `link w1 -- (12, 12)`"),
    "missing-range": _shaped("ranges are written `radio range N`, `move range N`, ..."),
    "lattice-shape": _shaped(),
    "unquoted-include": _shaped('the path is a quoted string: `include "common.mission"`'),
}


# --------------------------------------------------------------------------- by expectation


def _by_expectation(
    found: _Found, expected: frozenset[str], context: _Scanned, path: str
) -> Diagnostic:
    previous = context.previous
    if found.first_on_line and previous is not None and previous[0] == ",":
        return Diagnostic(
            "E010",
            f"a comma at the end of line {previous[1]} continues the statement onto this line",
            Span(path, previous[1], previous[2], previous[1], previous[3]),
            help="remove the trailing comma, or finish the list on this line",
        )
    if found.is_keyword and "NAME" in expected:
        return _diagnostic(
            "E015",
            f"`{found.value}` is a keyword and cannot be used as a name",
            found,
            path,
            help=f"choose another name, such as `{found.value}_1`",
        )
    if len(expected & _STATEMENT_TERMINALS) > 3:
        return _unknown_statement(found, path)
    if context.statement_word == "at" and (
        expected <= {"STEP", "INT", "COLON"} or expected >= _EVENT_TERMINALS
    ):
        return _unknown_event(found, expected, context, path)
    if (diagnostic := _unit_after_number(found, expected, context, path)) is not None:
        return diagnostic
    if "COMMA" in expected and found.type in ("NAME", "INT", "LPAR"):
        return _missing_comma(found, expected, context, path)
    if expected == {"AT"}:
        return _missing_at(found, expected, context, path)
    return _shaped()(found, expected, context, path)


_UNITS = {
    "radio": "ranges are in grid units",
    "move": "ranges are in grid units",
    "sensing": "ranges are in grid units",
    "horizon": "the horizon is a number of steps",
}


def _unit_after_number(
    found: _Found, expected: frozenset[str], context: _Scanned, path: str
) -> Diagnostic | None:
    """`radio range 800 m`: a unit after a number, where the language has none."""
    previous = context.previous
    word = context.statement_word
    if not (
        found.type == "NAME"
        and not found.first_on_line
        and previous is not None
        and previous[0].lstrip("-").isdigit()
        and expected & {"_NL", "$END"}
        and word in _UNITS
    ):
        return None
    return _diagnostic(
        "E010",
        f"`{found.value}` after the number: {_UNITS[word]}, written without a unit",
        found,
        path,
        help=f"write `{word} {'range ' if word != 'horizon' else ''}{previous[0]}`; "
        "scale the grid if a unit of yours is not one grid unit",
    )


def _unknown_statement(found: _Found, path: str) -> Diagnostic:
    if found.type == "NAME":
        guess = _closest(found.value, STATEMENT_KEYWORDS)
        suggestion = f"; did you mean `{guess}`?" if guess else ""
        help = f"`{SYNTAX_TEMPLATES[guess]}`" if guess else _STATEMENT_HELP
        return _diagnostic(
            "E011", f"unknown statement `{found.value}`{suggestion}", found, path, help
        )
    if found.value in EVENT_KEYWORDS and found.is_keyword:
        return _diagnostic(
            "E011", f"`{found.value}` cannot start a statement", found, path, _EVENT_HELP
        )
    if found.is_keyword:
        return _diagnostic(
            "E011", f"`{found.value}` cannot start a statement", found, path, _STATEMENT_HELP
        )
    return _diagnostic(
        "E010", f"expected a statement, found {found.describe()}", found, path, _STATEMENT_HELP
    )


def _closest(word: str, candidates: Iterable[str]) -> str | None:
    """The candidate the word is a slip of: a case slip (`UAV`) first, else the closest spelling."""
    candidates = list(candidates)
    if word.lower() in candidates:
        return word.lower()
    matches = difflib.get_close_matches(word, candidates, n=1, cutoff=0.6)
    return matches[0] if matches else None


# --------------------------------------------------------------------------- from the text


def _unclosed_parenthesis(found: _Found, context: _Scanned, path: str) -> Diagnostic | None:
    """An error after an unclosed `(` on an earlier line is reported as that `(`."""
    if not context.open_parens:
        return None
    line, column = context.open_parens[-1]
    if not (found.type == "$END" or (found.first_on_line and found.line > line)):
        return None
    return Diagnostic(
        "E014",
        "unclosed parenthesis: `(` is never closed",
        found.span(path),
        help="close the coordinate with `)` on its statement",
        notes=(("the parenthesis opened here", Span(path, line, column, line, column + 1)),),
    )


_CHARACTER_HELP = {
    "-": "a negative number is written `-3`, without a space; a pair is joined with `--`",
    "=": "statements have no `=`: write for example `radio range 7`",
    ";": "write one statement per line, without `;`",
    "'": 'strings use double quotes: "..."',
    "\r": "a carriage return must be followed by a newline",
    ".": "a decimal number has digits on both sides of the point: `47.0`, `0.5`",
}


def _unexpected_character(error: UnexpectedCharacters, text: str, path: str) -> Diagnostic:
    line, column = error.line, error.column
    char = error.char
    if char == '"':
        end = text.find("\n", error.pos_in_stream)
        end = len(text) if end < 0 else end
        length = len(text[error.pos_in_stream : end].rstrip("\r"))
        return Diagnostic(
            "E019",
            'unterminated string: the closing `"` is missing',
            Span(path, line, column, line, column + max(length, 1)),
            help='a string ends on its own line with `"`',
        )
    before = text[error.pos_in_stream - 1 : error.pos_in_stream]
    after = text[error.pos_in_stream + 1 : error.pos_in_stream + 2]
    if char == "." and before.isdigit() and after.isdigit():
        return Diagnostic(
            "E018",
            f"unexpected `{char}` in a number: coordinates and ranges are integer grid units",
            Span(path, line, column, line, column + 1),
            help="write a whole number such as `6`; scale the grid for finer positions",
        )
    shown = f"`{char}`" if char.isprintable() and not char.isspace() else f"U+{ord(char):04X}"
    help = _CHARACTER_HELP.get(char)
    if help is None and char.isalpha():
        help = "names use the ASCII letters, digits and `_`"
    return Diagnostic(
        "E018",
        f"unexpected character {shown}",
        Span(path, line, column, line, column + 1),
        help=help,
    )
