"""The grammar itself: conflict-free LALR, one cached parser, keywords derived from it."""

from __future__ import annotations

import logging
import re
from pathlib import Path

from lark import Lark

from uavdsl.diagnostics import MissionError
from uavdsl.grammar import codes
from uavdsl.grammar.parser import parse
from uavdsl.grammar.syntax import (
    EVENT_KEYWORDS,
    KEYWORDS,
    STATEMENT_KEYWORDS,
    mission_parser,
)

GRAMMAR_DIR = Path(codes.__file__).parent


def test_the_grammar_has_no_lalr_conflicts() -> None:
    # Lark resolves shift/reduce conflicts silently (as shifts) unless asked to
    # log them; strict mode would refuse them but needs the optional `interegular`.
    records: list[logging.LogRecord] = []
    handler = logging.Handler()
    handler.emit = records.append  # type: ignore[method-assign]
    lark_logger = logging.getLogger("lark")
    old_level = lark_logger.level
    lark_logger.addHandler(handler)
    lark_logger.setLevel(logging.DEBUG)
    try:
        Lark(
            (GRAMMAR_DIR / "mission.lark").read_text("utf-8"),
            parser="lalr",
            lexer="contextual",
            debug=True,
        )
    finally:
        lark_logger.removeHandler(handler)
        lark_logger.setLevel(old_level)
    conflicts = [r.getMessage() for r in records if "conflict" in r.getMessage().lower()]
    assert conflicts == []


def test_the_parser_is_built_once() -> None:
    assert mission_parser() is mission_parser()


def test_every_quoted_word_of_the_grammar_is_a_keyword() -> None:
    grammar = (GRAMMAR_DIR / "mission.lark").read_text("utf-8")
    quoted = set(re.findall(r'"([a-z]+)"', grammar))
    assert quoted == set(KEYWORDS)
    assert set(STATEMENT_KEYWORDS) <= KEYWORDS
    assert set(EVENT_KEYWORDS) <= KEYWORDS


def test_objective_names_are_names_not_keywords() -> None:
    assert {"length", "staleness"}.isdisjoint(KEYWORDS)


def test_every_keyword_is_refused_as_a_name() -> None:
    for keyword in sorted(KEYWORDS):
        try:
            parse(f"relay {keyword} at (0, 0)", "k.mission")
        except MissionError as error:
            assert error.diagnostics[0].code == "E015", keyword
        else:
            raise AssertionError(f"`{keyword}` was accepted as a name")


def test_rules_have_unique_codes_and_kebab_case_names() -> None:
    seen = [r.code for r in codes.RULES]
    assert len(seen) == len(set(seen))
    for rule in codes.RULES:
        assert re.fullmatch(r"E0\d\d", rule.code)
        assert re.fullmatch(r"[a-z0-9]+(-[a-z0-9]+)*", rule.name)
        assert rule.summary.endswith(".")


def test_every_code_raised_in_the_grammar_package_is_a_rule() -> None:
    defined = {rule.code for rule in codes.RULES}
    used = set()
    for module in GRAMMAR_DIR.glob("*.py"):
        if module.name != "codes.py":
            used |= set(re.findall(r'"(E\d{3})"', module.read_text("utf-8")))
    assert used == defined


def _first_code(text: str) -> str | None:
    try:
        parse(text, "r.mission")
    except MissionError as error:
        return error.diagnostics[0].code
    return None


def test_each_syntax_rule_bad_example_triggers_it_and_the_good_one_parses() -> None:
    for rule in codes.RULES:
        if rule.code[:3] in ("E01",) or rule.code in ("E005", "E006"):
            assert _first_code(rule.bad) == rule.code, rule.code
            assert _first_code(rule.good) is None, rule.code


def _canonical_tables(grammar: str) -> list:
    """The LALR tables with states renumbered in breadth-first order (Lark's numbers vary)."""
    table = Lark(grammar, parser="lalr").parser.parser.parser.parse_table
    start = table.start_states["start"]
    order, queue, rows = {start: 0}, [start], []
    while queue:
        state = queue.pop(0)
        row = []
        for terminal, (action, target) in sorted(table.states[state].items()):
            if action.name == "Shift":
                if target not in order:
                    order[target] = len(order)
                    queue.append(target)
                row.append((terminal, order[target]))
            else:
                row.append((terminal, str(target)))
        rows.append(row)
    return rows


def test_keeping_tokens_does_not_change_the_parse_tables() -> None:
    # `!rule` keeps keyword tokens for the AST builder's spans (tree-less mode);
    # it must not change what the parser accepts or its states (error messages).
    grammar = (GRAMMAR_DIR / "mission.lark").read_text("utf-8")
    plain = re.sub(r"^!(\w+):", r"\1:", grammar, flags=re.M)
    assert plain != grammar
    assert _canonical_tables(plain) == _canonical_tables(grammar)
