"""The catalogue: stable codes, kebab-case names, examples that do what they say, fresh docs."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from uavdsl.checks import codes as check_codes
from uavdsl.checks.catalogue import DuplicateCodeError, catalogue, collect
from uavdsl.checks.docs import render_docs
from uavdsl.checks.lint import lint
from uavdsl.checks.resolve import check
from uavdsl.diagnostics import Rule
from uavdsl.grammar.loader import load_text

DOCS = Path(__file__).resolve().parents[2] / "docs" / "diagnostics.md"


def _codes_of(text: str) -> list[str]:
    result = check(load_text(text, "example.mission"))
    found = [d.code for d in result.diagnostics]
    if result.mission is not None:
        found += [d.code for d in lint(result.mission)]
    return found


@pytest.mark.parametrize("rule", check_codes.RULES, ids=lambda r: r.code)
def test_the_bad_example_triggers_the_rule_and_the_good_one_is_clean(rule: Rule) -> None:
    assert rule.code in _codes_of(rule.bad)
    assert _codes_of(rule.good) == []


def test_codes_and_names_are_well_formed() -> None:
    for code, rule in catalogue().items():
        assert code == rule.code
        assert re.fullmatch(r"[EW]\d{3}", code), code
        assert re.fullmatch(r"[a-z0-9]+(-[a-z0-9]+)*", rule.name), rule.name
        assert rule.summary and rule.bad and rule.good


def test_names_are_unique_across_the_catalogue() -> None:
    names = [r.name for r in catalogue().values()]
    assert len(names) == len(set(names))


def test_the_catalogue_is_ordered_by_code() -> None:
    assert list(catalogue()) == sorted(catalogue())


def test_a_code_defined_twice_fails_loudly() -> None:
    r = Rule("E101", "x", "s", "b", "g")
    with pytest.raises(DuplicateCodeError, match="E101"):
        collect({"a": (r,), "b": (r,)})


def test_the_committed_diagnostics_doc_is_up_to_date() -> None:
    assert DOCS.read_text(encoding="utf-8") == render_docs(), (
        "regenerate with: python -m uavdsl.checks.docs > docs/diagnostics.md"
    )


def test_the_docs_have_a_section_for_every_code() -> None:
    text = render_docs()
    for code, rule in catalogue().items():
        assert f"### {code} {rule.name}\n" in text
