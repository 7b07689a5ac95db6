"""A faster drop-in for Lark's contextual lexer, specialised to grammars like ours.

Lark's contextual lexer costs about 3 µs per token: every token, ignored white
space included, is one trip through a general scanner loop. Parsing a
10^4-statement mission spends most of its time there. :class:`MissionLexer`
produces the same tokens with one regular-expression match per token (leading
white space and comments are skipped by the same match) and with line and
column bookkeeping reduced to what the mission language needs.

It is built from the terminals Lark compiled from ``mission.lark``, never from
a second copy of them, and it keeps the contextual lexer's observable
behaviour, on which the friendly error messages depend:

- the terminals are tried in Lark's order, and keywords that the NAME pattern
  also matches are recognised from NAME tokens, as Lark's lexer does;
- a token that the current parser state cannot accept (NAME and ``_NL`` are
  always accepted, see ``always_accept`` in :mod:`uavdsl.grammar.syntax`) raises
  :class:`~lark.exceptions.UnexpectedToken` from the lexer, before any
  post-lexer sees it, like the contextual lexer's fallback to its root lexer;
- a character no terminal matches raises
  :class:`~lark.exceptions.UnexpectedCharacters` at the same position.

The equivalence rests on one property of the grammar: apart from keywords
inside NAME, no two terminals can match at the same position (they differ in
their first character, or in the second one for ``--`` versus a negative
number), so trying only the state's terminals or all of them gives the same
token. ``tests/grammar/test_lexer.py`` checks that property on every short text
and compares both lexers' outcomes on edge cases and mutated missions; a
grammar change that breaks the property fails there.

Lark's lexer state (``lexer_state.line_ctr``, ``last_token``) is written back
only when lexing stops (the end of the text, or a lexer error), not per token:
nothing reads it in between, and after a parser error nothing resumes lexing.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any

from lark import Token, UnexpectedCharacters, UnexpectedToken
from lark.lexer import Lexer, LexerState

__all__ = ["MissionLexer", "LayoutScanner"]

_new_token = getattr(Token, "_future_new", Token)
"""``Token(...)`` without the check for the deprecated ``type_`` keyword that
``Token.__new__`` makes on every call (a tenth of the lexer's time); the public
constructor if a Lark release drops the classmethod. Same arguments, same token."""


def _may_span_lines(regexp: str) -> bool:
    """Whether a terminal's text may contain a line break (Lark's own test, conservative)."""
    return (
        "\n" in regexp
        or "\\n" in regexp
        or "\\s" in regexp
        or "[^" in regexp
        or ("(?s" in regexp and "." in regexp)
    )


def _lark_order(terminal: Any) -> tuple:
    """The order in which Lark's scanner tries terminals (the first that matches wins)."""
    pattern = terminal.pattern
    return (-terminal.priority, -pattern.max_width, -len(pattern.value), terminal.name)


class MissionLexer(Lexer):
    """Lark custom-lexer interface 2: ``lex(lexer_state, parser_state)`` yields tokens."""

    __future_interface__ = 2

    def __init__(self, conf: Any) -> None:
        if conf.callbacks or conf.g_regex_flags or conf.use_bytes:
            raise ValueError("MissionLexer supports no lexer callbacks, regex flags or bytes")
        self.always_accept = frozenset(conf.postlex.always_accept if conf.postlex else ())
        self.ignore = frozenset(conf.ignore)
        self.terminals_by_name = conf.terminals_by_name
        patterns = [t for t in conf.terminals if t.pattern.type == "re"]
        # A keyword that a pattern (NAME) matches whole is not scanned for: it is
        # recognised by looking the matched word up, as Lark's lexer does.
        self.embedded: dict[str, dict[str, str]] = {}
        scanned = list(patterns)
        for terminal in conf.terminals:
            if terminal.pattern.type != "str":
                continue
            word = terminal.pattern.value
            host = next((p for p in patterns if re.fullmatch(p.pattern.to_regexp(), word)), None)
            if host is None:
                scanned.append(terminal)
            else:
                self.embedded.setdefault(host.name, {})[word] = terminal.name
        scanned.sort(key=_lark_order)
        self.keywords = frozenset(n for words in self.embedded.values() for n in words.values())
        self.multiline = frozenset(
            t.name for t in scanned if _may_span_lines(t.pattern.to_regexp())
        )
        skip = "|".join(t.pattern.to_regexp() for t in scanned if t.name in self.ignore)
        alternatives = "|".join(
            f"(?P<{t.name}>{t.pattern.to_regexp()})" for t in scanned if t.name not in self.ignore
        )
        # Atomic: white space and comments are skipped once, never re-tried in
        # pieces when no token follows (that would be exponential).
        self.skip = re.compile(f"(?>(?:{skip})*)" if skip else "")
        self.scanner = re.compile(f"{self.skip.pattern}(?:{alternatives})")

    def lex(self, lexer_state: LexerState, parser_state: Any) -> Iterator[Token]:
        """The tokens of ``lexer_state.text`` from its current position, for ``parser_state``."""
        source = lexer_state.text  # a TextSlice (Lark 1.3), or the text itself
        text, end = (source, len(source)) if isinstance(source, str) else (source.text, source.end)
        counter = lexer_state.line_ctr
        pos, line, line_start = counter.char_pos, counter.line, counter.line_start_pos
        last: Token | None = lexer_state.last_token
        match, embedded, multiline = self.scanner.match, self.embedded, self.multiline
        new_token = _new_token
        always, states = self.always_accept, parser_state.parse_conf.states
        while pos < end:
            found = match(text, pos, end)
            if found is None:
                pos = self.skip.match(text, pos, end).end()
                if pos >= end:  # only white space and comments were left
                    break
                self._save(lexer_state, pos, line, line_start, last)
                raise UnexpectedCharacters(
                    text,
                    pos,
                    line,
                    pos - line_start + 1,
                    allowed=self._allowed(parser_state) or {"<END-OF-FILE>"},
                    token_history=last and [last],
                    state=parser_state,
                    terminals_by_name=self.terminals_by_name,
                )
            kind = found.lastgroup
            start, pos = found.start(kind), found.end()
            value = text[start:pos]
            column = start - line_start + 1
            if kind in multiline and "\n" in value:
                first_line = line
                line += value.count("\n")
                line_start = start + value.rindex("\n") + 1
                token = new_token(
                    kind, value, start, first_line, column, line, pos - line_start + 1, pos
                )
            else:
                words = embedded.get(kind)
                token = new_token(
                    kind if words is None else words.get(value, kind),
                    value,
                    start,
                    line,
                    column,
                    line,
                    column + pos - start,
                    pos,
                )
            if kind not in always and kind not in states[parser_state.position]:
                # The contextual lexer's state lexer would not have matched this token;
                # its fallback reports it as unexpected before anything else sees it.
                self._save(lexer_state, pos, line, line_start, token)
                raise UnexpectedToken(
                    token,
                    self._allowed(parser_state),
                    state=parser_state,
                    token_history=last and [last],
                    terminals_by_name=self.terminals_by_name,
                )
            last = token
            yield token
        self._save(lexer_state, end, line, line_start, last)

    def _allowed(self, parser_state: Any) -> set[str]:
        """The terminals the contextual lexer would have tried in this state, as Lark reports."""
        accepts = set(parser_state.parse_conf.states[parser_state.position]) | self.always_accept
        return {
            name
            for name in accepts
            if name in self.terminals_by_name
            and name not in self.ignore
            and name not in self.keywords
        }

    @staticmethod
    def _save(
        lexer_state: LexerState, pos: int, line: int, line_start: int, last: Token | None
    ) -> None:
        """Leave Lark's lexer state where this lexer stopped (only read for error reports)."""
        counter = lexer_state.line_ctr
        counter.char_pos, counter.line, counter.line_start_pos = pos, line, line_start
        counter.column = pos - line_start + 1
        lexer_state.last_token = last


class LayoutScanner:
    """The tokens of one line of text, comments included, without any parser state.

    For tools that look at how a mission is written rather than what it means
    (the formatter, syntax highlighting tests): built from the same terminals
    as :class:`MissionLexer`, tried in the same order, with keywords left as
    the NAME they are spelled with. :meth:`scan` gives ``(terminal, text)``
    pairs, the white space of ``skip`` dropped, or ``None`` when some character
    of the line starts no token (a statement written in a newer version of the
    language, or a typo): such a line is for the caller to leave alone.
    """

    def __init__(self, terminals: Any, skip: tuple[str, ...] = ("WS",)) -> None:
        patterns = [t for t in terminals if t.pattern.type == "re"]
        scanned = [
            t
            for t in terminals
            if t.name not in skip
            and not (
                t.pattern.type == "str"
                and any(re.fullmatch(p.pattern.to_regexp(), t.pattern.value) for p in patterns)
            )
        ]
        scanned.sort(key=_lark_order)
        space = "|".join(t.pattern.to_regexp() for t in terminals if t.name in skip)
        alternatives = "|".join(f"(?P<{t.name}>{t.pattern.to_regexp()})" for t in scanned)
        self._skip = re.compile(f"(?>(?:{space})*)" if space else "")
        self._token = re.compile(f"{self._skip.pattern}(?:{alternatives})")

    def scan(self, line: str) -> list[tuple[str, str]] | None:
        """The ``(terminal name, text)`` tokens of ``line``, or ``None`` if it cannot be lexed."""
        tokens: list[tuple[str, str]] = []
        pos, end = 0, len(line)
        while pos < end:
            found = self._token.match(line, pos)
            if found is None:
                if self._skip.match(line, pos).end() >= end:
                    break  # only white space was left
                return None
            kind = found.lastgroup
            tokens.append((kind, found.group(kind)))
            pos = found.end()
        return tokens
