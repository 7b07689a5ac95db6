"""The one catalogue of diagnostic codes, collected from every stage that defines some.

Each stage keeps its rules next to its code (``uavdsl.grammar.codes``,
``uavdsl.checks.codes``, ...); this module merges them in code order so that the
docs, the SARIF ``rules`` array and the JSON ``name`` field all read from one
place. A code defined twice is a programming error and fails at import.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from functools import cache
from types import MappingProxyType

from uavdsl.diagnostics import Rule, Severity

__all__ = [
    "STAGE_MODULES",
    "MISSION_STAGE_MODULES",
    "catalogue",
    "collect",
    "stage_rules",
    "rule_for",
    "default_severity",
    "DuplicateCodeError",
]

STAGE_MODULES: tuple[str, ...] = (
    "uavdsl.grammar.codes",
    "uavdsl.checks.codes",
    "uavdsl.plan",
    "uavdsl.render.codes",
    "uavdsl.export.codes",
    "uavdsl.checks.formats",
)
"""Modules exposing ``RULES: tuple[Rule, ...]``; a later stage appends its module here."""

MISSION_STAGE_MODULES: tuple[str, ...] = ("uavdsl.grammar.codes", "uavdsl.checks.codes")
"""The stages whose rules are about mission files: each of their codes has YAML cases
in ``tests/diagnostics/cases`` and examples that are missions."""


class DuplicateCodeError(RuntimeError):
    """Two rules claim the same code: the catalogue would be ambiguous."""


def collect(groups: Mapping[str, tuple[Rule, ...]]) -> Mapping[str, Rule]:
    """Merge rule groups (module name -> rules) into one mapping ordered by code."""
    merged: dict[str, tuple[str, Rule]] = {}
    for module, rules in groups.items():
        for r in rules:
            if r.code in merged:
                raise DuplicateCodeError(
                    f"diagnostic code {r.code} is defined by {merged[r.code][0]} and {module}"
                )
            merged[r.code] = (module, r)
    return MappingProxyType({code: merged[code][1] for code in sorted(merged)})


def stage_rules(modules: tuple[str, ...] = STAGE_MODULES) -> dict[str, tuple[Rule, ...]]:
    """The rules of each stage module, by module name."""
    return {m: tuple(importlib.import_module(m).RULES) for m in modules}


@cache
def catalogue() -> Mapping[str, Rule]:
    """Every rule of every stage, keyed and ordered by code."""
    return collect(stage_rules())


def rule_for(code: str) -> Rule | None:
    return catalogue().get(code)


def default_severity(code: str) -> Severity:
    """``W`` codes are warnings; every other code is an error."""
    return Severity.WARNING if code.startswith("W") else Severity.ERROR
