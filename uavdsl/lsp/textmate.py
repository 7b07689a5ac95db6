"""The TextMate grammar of mission files (``editors/uavdsl.tmLanguage.json``), from the grammar.

Regenerate it after a keyword is added to ``mission.lark``::

    python -m uavdsl.lsp.textmate > editors/uavdsl.tmLanguage.json

Every keyword of the grammar gets a scope; the words whose role is known are
grouped (declarations, events, settings), any other keyword is
``keyword.other.uavdsl``. ``tests/lsp/test_editor_files.py`` fails when the
file is not what this module generates, or when a keyword has no scope.
"""

from __future__ import annotations

import json
import re
import sys

from uavdsl.grammar.syntax import KEYWORDS

__all__ = ["SCOPE_NAME", "KEYWORD_SCOPES", "textmate_grammar", "main"]

SCOPE_NAME = "source.uavdsl"

_DECLARATIONS = ("base", "relay", "target", "waypoint", "uav")
KEYWORD_SCOPES: dict[str, tuple[str, ...]] = {
    "keyword.declaration.uavdsl": ("mission", *_DECLARATIONS, "waypoints", "include"),
    "keyword.control.event.uavdsl": (
        "at",
        "step",
        "fail",
        "repair",
        "abort",
        "lose",
        "divert",
        "block",
        "unblock",
    ),
    "keyword.other.setting.uavdsl": (
        "radio",
        "move",
        "sensing",
        "range",
        "horizon",
        "optimize",
        "link",
        "nofly",
        "from",
        "to",
        # statements announced for the language; a word appears only once the grammar has it
        "network",
        "bandwidth",
        "loss",
        "picture",
        "size",
        "priority",
        "traffic",
        "rate",
        "origin",
        "cell",
        "altitude",
        "duration",
        "lost",
        "hold",
        "return",
        "share",
        "plans",
    ),
}


def _words(words: list[str]) -> str:
    return (
        r"\b(?:"
        + "|".join(re.escape(w) for w in sorted(words, key=lambda w: (-len(w), w)))
        + r")\b"
    )


def textmate_grammar(keywords: frozenset[str] = KEYWORDS) -> dict:
    """The grammar as a JSON-ready dictionary, for the keywords of the mission language."""
    grouped = {
        scope: [w for w in words if w in keywords] for scope, words in KEYWORD_SCOPES.items()
    }
    known = {w for words in grouped.values() for w in words}
    grouped["keyword.other.uavdsl"] = sorted(keywords - known)
    keyword_patterns = [
        {"name": scope, "match": _words(words)} for scope, words in grouped.items() if words
    ]
    declared = "|".join(_DECLARATIONS)
    return {
        "$schema": "https://raw.githubusercontent.com/martinring/tmlanguage/master/tmlanguage.json",
        "name": "uavdsl mission",
        "scopeName": SCOPE_NAME,
        "fileTypes": ["mission"],
        "patterns": [
            {"include": "#comment"},
            {"include": "#string"},
            {"include": "#declaration"},
            {"include": "#keyword"},
            {"include": "#number"},
            {"include": "#operator"},
            {"include": "#punctuation"},
            {"include": "#name"},
        ],
        "repository": {
            "comment": {"name": "comment.line.number-sign.uavdsl", "match": "#.*$"},
            "string": {
                "name": "string.quoted.double.uavdsl",
                "begin": '"',
                "end": '"|$',
                "patterns": [{"name": "constant.character.escape.uavdsl", "match": r"\\."}],
            },
            "declaration": {
                "comment": "The name a statement declares: `mission NAME`, `relay NAME at ...`.",
                "match": rf"^\s*(mission|{declared})\s+([A-Za-z_][A-Za-z0-9_]*)",
                "captures": {
                    "1": {"name": "keyword.declaration.uavdsl"},
                    "2": {"name": "entity.name.type.uavdsl"},
                },
            },
            "keyword": {"patterns": keyword_patterns},
            "number": {
                "name": "constant.numeric.uavdsl",
                "match": r"(?<![A-Za-z0-9_])-?[0-9]+(?:\.[0-9]+)?%?",
            },
            "operator": {"name": "keyword.operator.uavdsl", "match": "--|->"},
            "punctuation": {
                "patterns": [
                    {"name": "punctuation.separator.uavdsl", "match": "[,:]"},
                    {"name": "punctuation.section.parens.uavdsl", "match": r"[()]"},
                ]
            },
            "name": {
                "name": "variable.other.uavdsl",
                "match": r"\b[A-Za-z_][A-Za-z0-9_]*\b",
            },
        },
    }


def main() -> None:
    sys.stdout.write(json.dumps(textmate_grammar(), indent=2) + "\n")


if __name__ == "__main__":
    main()
