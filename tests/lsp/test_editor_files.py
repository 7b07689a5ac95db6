"""The editor files: the TextMate grammar covers the language's keywords, the VS Code manifest fits.

The keyword list is read from ``mission.lark`` here, independently of the
module that generates the TextMate grammar, so neither can drift.
"""

from __future__ import annotations

import json
import re
from importlib import resources
from pathlib import Path

import pytest
from typer.testing import CliRunner

from uavdsl.cli import app
from uavdsl.lsp.textmate import SCOPE_NAME, textmate_grammar

ROOT = Path(__file__).resolve().parents[2]
EDITORS = ROOT / "editors"
GRAMMAR = json.loads((EDITORS / "uavdsl.tmLanguage.json").read_text(encoding="utf-8"))
MANIFEST = json.loads((EDITORS / "vscode" / "package.json").read_text(encoding="utf-8"))
LARK = resources.files("uavdsl.grammar").joinpath("mission.lark").read_text(encoding="utf-8")
GRAMMAR_KEYWORDS = sorted(
    set(re.findall(r'"([A-Za-z_][A-Za-z0-9_]*)"', re.sub(r"//[^\n]*", "", LARK)))
)


def test_the_textmate_grammar_is_what_the_generator_makes() -> None:
    assert textmate_grammar() == GRAMMAR, (
        "regenerate: python -m uavdsl.lsp.textmate > editors/uavdsl.tmLanguage.json"
    )


def _rules(rule: dict) -> list[dict]:
    """The leaf rules reached from a pattern (includes followed)."""
    if "include" in rule:
        return _rules(GRAMMAR["repository"][rule["include"].removeprefix("#")])
    if "patterns" in rule and "match" not in rule and "begin" not in rule:
        return [leaf for inner in rule["patterns"] for leaf in _rules(inner)]
    return [rule]


TOP = [leaf for rule in GRAMMAR["patterns"] for leaf in _rules(rule)]


def scopes(line: str) -> list[tuple[str, str]]:
    """A minimal TextMate tokenizer: earliest match wins, the first rule on ties."""
    found: list[tuple[str, str]] = []
    pos = 0
    while pos < len(line):
        best = None
        for rule in TOP:
            pattern = rule.get("match") or rule["begin"]
            match = re.compile(pattern).search(line, pos)
            if (
                match
                and match.end() > match.start()
                and (best is None or match.start() < best[0].start())
            ):
                best = (match, rule)
        if best is None:
            break
        match, rule = best
        if "begin" in rule:
            end = re.compile(rule["end"]).search(line, match.end())
            stop = end.end() if end else len(line)
            found.append((line[match.start() : stop], rule["name"]))
            pos = stop
            continue
        if "captures" in rule:
            for group, capture in sorted(rule["captures"].items()):
                found.append((match.group(int(group)), capture["name"]))
        else:
            found.append((match.group(0), rule["name"]))
        pos = match.end()
    return found


@pytest.mark.parametrize("keyword", GRAMMAR_KEYWORDS)
def test_every_keyword_of_the_grammar_has_a_keyword_scope(keyword: str) -> None:
    assert GRAMMAR_KEYWORDS, "keywords were found in mission.lark"
    ((text, scope),) = [t for t in scopes(f"{keyword} ") if t[0] == keyword]
    assert scope.startswith("keyword."), (keyword, scope)


def test_names_that_contain_keywords_are_names() -> None:
    assert scopes("linkw1 relays at_x") == [
        ("linkw1", "variable.other.uavdsl"),
        ("relays", "variable.other.uavdsl"),
        ("at_x", "variable.other.uavdsl"),
    ]


def test_a_declaration_line_gets_the_scopes_a_reader_expects() -> None:
    assert scopes('relay r1 at (3, -4)  # "quoted" in a comment') == [
        ("relay", "keyword.declaration.uavdsl"),
        ("r1", "entity.name.type.uavdsl"),
        ("at", "keyword.control.event.uavdsl"),
        ("(", "punctuation.section.parens.uavdsl"),
        ("3", "constant.numeric.uavdsl"),
        (",", "punctuation.separator.uavdsl"),
        ("-4", "constant.numeric.uavdsl"),
        (")", "punctuation.section.parens.uavdsl"),
        ('# "quoted" in a comment', "comment.line.number-sign.uavdsl"),
    ]


def test_strings_events_and_operators() -> None:
    assert scopes('mission m "a # not a comment"') == [
        ("mission", "keyword.declaration.uavdsl"),
        ("m", "entity.name.type.uavdsl"),
        ('"a # not a comment"', "string.quoted.double.uavdsl"),
    ]
    assert ("--", "keyword.operator.uavdsl") in scopes("at step 3: block a -- b")
    assert ("40%", "constant.numeric.uavdsl") in scopes("network loss 5% to 40%")
    assert ("->", "keyword.operator.uavdsl") in scopes("traffic r4 -> hb")


def test_the_vscode_extension_uses_the_grammar_and_starts_the_server() -> None:
    contributes = MANIFEST["contributes"]
    (language,) = contributes["languages"]
    assert language["extensions"] == [".mission"]
    (grammar,) = contributes["grammars"]
    assert (grammar["language"], grammar["scopeName"]) == (language["id"], SCOPE_NAME)
    assert grammar["path"] == "./syntaxes/uavdsl.tmLanguage.json"
    assert "../uavdsl.tmLanguage.json" in MANIFEST["scripts"]["build"]
    assert MANIFEST["activationEvents"] == [f"onLanguage:{language['id']}"]
    assert "vscode-languageclient" in MANIFEST["dependencies"]
    extension = (EDITORS / "vscode" / MANIFEST["main"]).read_text(encoding="utf-8")
    assert 'require("vscode-languageclient/node")' in extension
    default = contributes["configuration"]["properties"]["uavdsl.server.command"]["default"]
    assert default == ["uavdsl", "lsp"]
    assert (EDITORS / "vscode" / "language-configuration.json").is_file()
    assert CliRunner().invoke(app, [*default[1:], "--help"]).exit_code == 0
